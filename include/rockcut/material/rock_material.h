// The rock's constitutive description assembled from its parts
// (elasticity, yield surface, hardening), as subsection "Material".
#ifndef rockcut_material_rock_material_h
#define rockcut_material_rock_material_h

#include <deal.II/base/parameter_handler.h>

#include <rockcut/material/damage.h>
#include <rockcut/material/drucker_prager_plasticity.h>
#include <rockcut/material/elasticity.h>
#include <rockcut/material/hardening_table.h>
#include <rockcut/material/mohr_coulomb_plasticity.h>
#include <rockcut/material/rock_law.h>
#include <rockcut/material/softening.h>
#include <rockcut/material/yield_surface.h>

#include <memory>
#include <string>

namespace rockcut
{
  namespace material
  {
    using namespace dealii;

    /**
     * Parameters of subsection "Material": a name, the density and the
     * subsections "Elasticity", "Yield", "Hardening", "Softening" and
     * "Damage", each owned by its part of the rheology.
     */
    struct MaterialParameters
    {
      /** A label for output, e.g. "Carthage limestone". */
      std::string name = "rock";
      /** Mass density in kg/m^3. */
      double density = 2680;
      /** Elastic constants. */
      ElasticityParameters elasticity;
      /** Yield surface. */
      YieldParameters yield;
      /** Hardening table. */
      HardeningParameters hardening;
      /** Softening past the hardening table (Mohr-Coulomb). */
      SofteningParameters softening;
      /** Tensile damage (tension cut-off). */
      DamageParameters damage;
      /** Duvaut-Lions relaxation time in s (0: rate independent). */
      double relaxation_time = 0;

      /** Declare the entries of subsection "Material". */
      static void
      declare(ParameterHandler &prm);
      /** Read the entries of subsection "Material" and check them. */
      void
      parse(ParameterHandler &prm);

      /**
       * The checks across the subsections (also after a calibration or an
       * effect changed the values): softening only on Mohr-Coulomb, the
       * residual below the peak, and no snap-back of the return mapping.
       */
      void
      check_consistency() const;
    };

    /**
     * The Drucker-Prager plasticity described by @p parameters: the cone
     * from the match, and the hardening table converted to sigma_c.
     */
    DruckerPragerPlasticity
    make_drucker_prager(const MaterialParameters &parameters);

    /**
     * The strength model of a Mohr-Coulomb rock: the hardening table and
     * the residual strength converted to sigma_c, the angles and the
     * softening.
     */
    StrengthModel
    make_strength_model(const MaterialParameters &parameters);

    /** The plasticity model that "Yield/Surface" selects. */
    std::shared_ptr<const PlasticityModel>
    make_plasticity_model(const MaterialParameters &parameters);

    /**
     * The rock law described by @p parameters: the plasticity of
     * make_plasticity_model() and, if enabled, the tensile damage.
     */
    RockLaw
    make_rock_law(const MaterialParameters &parameters);
  } // namespace material
} // namespace rockcut

#endif
