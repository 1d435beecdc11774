// The Drucker-Prager cone and its match to Mohr-Coulomb.
#ifndef rockcut_material_yield_surface_h
#define rockcut_material_yield_surface_h

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace rockcut
{
  namespace material
  {
    using namespace dealii;

    /** The yield surface of the rock. */
    enum class YieldSurface
    {
      /** The Mohr-Coulomb pyramid itself (principal-stress return). */
      mohr_coulomb,
      /** A Drucker-Prager cone matched to Mohr-Coulomb. */
      drucker_prager
    };

    /** How a Drucker-Prager cone is fitted to a Mohr-Coulomb envelope. */
    enum class ConeMatch
    {
      outer,                    ///< triaxial compression corners
      inner,                    ///< triaxial extension corners
      plane_strain,             ///< plane strain, associated flow
      plane_strain_no_dilation, ///< plane strain, zero dilation
      none ///< the angles are the Drucker-Prager beta and psi themselves
    };

    /** What the strength column of the hardening table means. */
    enum class StrengthInput
    {
      ucs,     ///< uniaxial compressive yield stress sigma_c
      cohesion ///< Mohr-Coulomb cohesion c
    };

    /**
     * Parameters of subsection "Yield": the surface, friction and dilation
     * angles, the cone match and the meaning of the strength values.
     */
    struct YieldParameters
    {
      /** The surface. */
      YieldSurface surface = YieldSurface::mohr_coulomb;
      /** Friction angle in rad (Mohr-Coulomb phi, or beta for match none). */
      double friction_angle = 0.0;
      /** Dilation angle in rad (Mohr-Coulomb psi, or DP psi for none). */
      double dilation_angle = 0.0;
      /** Cone match. */
      ConeMatch match = ConeMatch::outer;
      /** Meaning of the hardening table's strength column. */
      StrengthInput strength_input = StrengthInput::ucs;

      /** Declare the entries of subsection "Yield". */
      static void
      declare(ParameterHandler &prm);
      /**
       * Read the entries of subsection "Yield" and check that the dilation
       * angle does not exceed the friction angle.
       */
      void
      parse(ParameterHandler &prm);
    };

    /**
     * The linear Drucker-Prager cone in the ABAQUS form
     *   F = q - p tan(beta) - (1 - tan(beta)/3) sigma_c,
     * with the plastic potential G = q - p tan(psi). Compression is positive
     * in p = -tr(sigma)/3 and q = sqrt(3/2 s:s). sigma_c is the uniaxial
     * compressive yield stress, which the hardening table provides.
     */
    struct DruckerPragerCone
    {
      /** tan(beta), the slope of the cone in the p-q plane. */
      double tan_beta = 0;
      /** tan(psi), the slope of the plastic potential. */
      double tan_psi = 0;
      /**
       * sigma_c / strength: the factor that turns the strength column of
       * the hardening table into sigma_c (1 for UCS input).
       */
      double strength_to_sigma_c = 1;

      /** Build the cone from the parameters of subsection "Yield". */
      static DruckerPragerCone
      from_parameters(const YieldParameters &parameters);

      /** The cohesion-like intercept d = (1 - tan(beta)/3) sigma_c. */
      double
      intercept(const double sigma_c) const
      {
        return (1 - tan_beta / 3) * sigma_c;
      }
    };

    /**
     * sigma_c / c of Mohr-Coulomb for the friction angle @p angle (rad):
     * 2 cos(phi)/(1 - sin(phi)).
     */
    double
    mohr_coulomb_sigma_c_per_cohesion(const double angle);

    /**
     * tan(beta) and the factor d/c of a Mohr-Coulomb match for the angle
     * @p angle (rad): returns {tan(beta), d/c}.
     */
    std::pair<double, double>
    mohr_coulomb_match(const double angle, const ConeMatch match);

    /** Name of a cone match as used in parameter files. */
    std::string
    to_string(const ConeMatch match);
  } // namespace material
} // namespace rockcut

#endif
