// The interface of a plasticity model at a material point, the history it
// keeps and the response it returns.
#ifndef rockcut_material_plasticity_model_h
#define rockcut_material_plasticity_model_h

#include <deal.II/base/symmetric_tensor.h>

#include <rockcut/material/damage.h>
#include <rockcut/material/elasticity.h>

#include <algorithm>
#include <cmath>

namespace rockcut
{
  namespace material
  {
    using namespace dealii;

    /** The history stored at a quadrature point. */
    struct MaterialPointState
    {
      /** Plastic strain tensor (3D, also in plane strain). */
      SymmetricTensor<2, 3> plastic_strain;
      /**
       * Equivalent plastic strain kappa, the hardening variable: the axial
       * plastic strain of a uniaxial or triaxial compression test (the
       * ABAQUS hardening variable), accumulated in every other path by the
       * same rule of the surface.
       */
      double equivalent_plastic_strain = 0;
      /**
       * How far the strength has softened from the end of the hardening
       * table towards the residual, in [0, 1]; it never decreases.
       */
      double softening = 0;
      /**
       * The factor L/h of the softening strain at this point (a crack band
       * of the crushing: Material/Softening/Softening band width over the
       * cell's size; 1 where the softening strain holds as given).
       */
      double band_factor = 1;
      /** The tensile damage variables. */
      DamageState damage;
    };

    /** Which branch of the return mapping produced a stress. */
    enum class ReturnType
    {
      /** No plastic flow. */
      elastic,
      /** A smooth part of the surface (the cone, or one Mohr-Coulomb plane). */
      cone,
      /** An edge where two Mohr-Coulomb planes meet. */
      edge,
      /** The apex of the cone or pyramid. */
      apex
    };

    /** Stress, tangent and updated history of one material evaluation. */
    struct MaterialResponse
    {
      /** Total Cauchy stress (tension positive), including initial stress. */
      SymmetricTensor<2, 3> stress;
      /** Tangent d stress / d strain (zero where not computed). */
      SymmetricTensor<4, 3> tangent;
      /** The history after this increment. */
      MaterialPointState state;
      /** The branch taken. */
      ReturnType return_type = ReturnType::elastic;
      /** The yield function at the returned stress (0 on the surface), Pa. */
      double yield_function = 0;
      /** The current uniaxial compressive strength sigma_c in Pa. */
      double yield_stress = 0;
    };

    /**
     * The yield function of @p response over a stress scale that does not
     * vanish when the cohesion has softened away: the larger of sigma_c and
     * the norm of the stress (1 Pa at least). 0 on the surface, positive
     * outside it.
     */
    inline double
    relative_yield_function(const MaterialResponse &response)
    {
      const double scale =
        std::max({response.yield_stress, response.stress.norm(), 1.0});
      return response.yield_function / scale;
    }

    /**
     * A small-strain plasticity model: the stress is
     * sigma = sigma_0 + C : (eps - eps_p), sigma_0 the initial (geostatic)
     * stress, with the plastic strain from a return mapping.
     */
    class PlasticityModel
    {
    public:
      /** Virtual destructor. */
      virtual ~PlasticityModel() = default;

      /**
       * Stress, tangent and new history for the total 3D strain @p strain
       * from the committed history @p committed and the initial stress
       * @p initial_stress, over the time increment @p time_increment (s,
       * for viscoplasticity).
       */
      virtual MaterialResponse
      evaluate(const SymmetricTensor<2, 3> &strain,
               const MaterialPointState    &committed,
               const SymmetricTensor<2, 3> &initial_stress,
               const double                 time_increment = 0) const = 0;

      /**
       * Whether evaluate() returns the consistent tangent; if not, the
       * caller differentiates the update numerically where it yields.
       */
      virtual bool
      has_consistent_tangent() const = 0;

      /** The uniaxial compressive strength in Pa at a committed state. */
      virtual double
      compressive_strength(const MaterialPointState &state) const = 0;

      /** The elasticity. */
      virtual const IsotropicElasticity &
      elasticity() const = 0;
    };

    /** p = -tr(sigma)/3 (compression positive). */
    inline double
    mean_pressure(const SymmetricTensor<2, 3> &stress)
    {
      return -trace(stress) / 3.0;
    }

    /** q = sqrt(3/2 s:s). */
    inline double
    von_mises_stress(const SymmetricTensor<2, 3> &stress)
    {
      const SymmetricTensor<2, 3> s = deviator(stress);
      return std::sqrt(1.5 * (s * s));
    }

    /**
     * Duvaut-Lions viscoplasticity on top of the inviscid return
     * @p inviscid at the strain @p strain: with the elastic trial state
     * (from @p committed, @p initial_stress and @p elastic) and
     * r = dt/eta, the stress, plastic strains and tangent are
     * (trial + r inviscid)/(1 + r), so that the stress relaxes towards the
     * inviscid return with time constant eta. The yield values are left to
     * the caller.
     */
    MaterialResponse
    duvaut_lions_blend(const MaterialResponse      &inviscid,
                       const SymmetricTensor<2, 3> &strain,
                       const SymmetricTensor<2, 3> &initial_stress,
                       const IsotropicElasticity   &elastic,
                       const MaterialPointState    &committed,
                       const double                 time_increment,
                       const double                 relaxation_time);
  } // namespace material
} // namespace rockcut

#endif
