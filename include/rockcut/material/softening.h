// Compressive failure as softening of the strength with the friction kept:
// the strength of the hardening table, then a pressure-dependent softening
// to a residual frictional strength, with the dilatancy dying out.
#ifndef rockcut_material_softening_h
#define rockcut_material_softening_h

#include <deal.II/base/parameter_handler.h>

#include <rockcut/material/hardening_table.h>

namespace rockcut
{
  namespace material
  {
    using namespace dealii;

    /** Parameters of subsection "Material/Softening". */
    struct SofteningParameters
    {
      /** Whether the strength softens past the end of the table. */
      bool enabled = false;
      /**
       * The residual value of the table's strength (UCS or cohesion, as
       * "Yield/Strength input" says), in Pa.
       */
      double residual_strength = 0;
      /** The residual friction angle in rad; negative: the peak angle. */
      double residual_friction_angle = -1;
      /** The plastic strain from the table's end to the residual at p = 0. */
      double softening_strain = 0.05;
      /**
       * p_d in Pa: the softening strain is
       * softening_strain (1 + p/p_d), p the mean pressure; 0: none.
       */
      double ductility_pressure = 0;
      /**
       * eps_psi: past the table's end tan(psi) falls as
       * exp(-(kappa - kappa_end)/eps_psi); 0: no decay.
       */
      double dilatancy_decay_strain = 0;
      /**
       * L: the width of the band over which the softening strain is
       * given, m (0: the softening strain holds at every point as given).
       * A cell of size h < L then softens over De_0 L/h (crack band).
       */
      double band_width = 0;

      /** Declare the entries of subsection "Softening". */
      static void
      declare(ParameterHandler &prm);
      /** Read and check the entries of subsection "Softening". */
      void
      parse(ParameterHandler &prm);
    };

    /** The strength parameters at one state: sigma_c, sin(phi), softening. */
    struct Strength
    {
      /** Uniaxial compressive strength sigma_c in Pa. */
      double sigma_c = 0;
      /** sin of the friction angle. */
      double sin_phi = 0;
      /** The softening fraction s in [0, 1]. */
      double softening = 0;
    };

    /**
     * The strength of a Mohr-Coulomb rock as a function of the equivalent
     * plastic strain kappa and the mean pressure p (compression positive):
     * up to the end kappa_end of the hardening table sigma_c is the table
     * and phi the peak angle; past it the softening fraction
     *   s = min(1, (kappa - kappa_end)/De(p)),  De(p) = De_0 (1 + <p>/p_d),
     * takes sigma_c linearly to the residual and phi to the residual angle,
     * while the dilatancy decays to a critical state:
     *   tan(psi) = tan(psi_0) exp(-(kappa - kappa_end)/eps_psi).
     * The friction is never softened below the residual angle, so crushed
     * rock keeps its frictional strength; the ductility rises with the
     * confinement. s never decreases at a point (the committed value is a
     * floor).
     */
    class StrengthModel
    {
    public:
      /**
       * Build from the table of sigma_c (Pa), the peak friction and
       * dilation angles (rad), the residual sigma_c (Pa) and the softening
       * parameters.
       */
      StrengthModel(const HardeningTable      &sigma_c_table,
                    const double               friction_angle,
                    const double               dilation_angle,
                    const double               residual_sigma_c,
                    const SofteningParameters &softening);

      /**
       * The strength at equivalent plastic strain @p kappa and mean
       * pressure @p pressure (Pa), with @p committed_softening the floor of s
       * and the softening strain times @p band_factor (the point's L/h).
       */
      Strength
      at(const double kappa,
         const double pressure,
         const double committed_softening,
         const double band_factor = 1.0) const;

      /** sin of the dilation angle at equivalent plastic strain kappa. */
      double
      sin_psi(const double kappa) const;

      /** The end of the hardening table, kappa_end. */
      double
      table_end() const
      {
        return kappa_end;
      }

      /** The hardening table of sigma_c. */
      const HardeningTable &
      table() const
      {
        return sigma_c;
      }

      /** The residual sigma_c in Pa. */
      double
      residual_sigma_c() const
      {
        return sigma_r;
      }

      /** sin of the residual friction angle. */
      double
      residual_sin_phi() const
      {
        return sin_phi_r;
      }

    private:
      HardeningTable      sigma_c;
      SofteningParameters parameters;
      double              kappa_end;
      double              sigma_end;
      double              sigma_r;
      double              sin_phi_peak;
      double              sin_phi_r;
      double              tan_psi_0;
    };
  } // namespace material
} // namespace rockcut

#endif
