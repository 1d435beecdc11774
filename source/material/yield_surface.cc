#include <rockcut/material/yield_surface.h>
#include <rockcut/parameters/declare_entry.h>
#include <rockcut/parameters/input_error.h>
#include <rockcut/parameters/units.h>

#include <cmath>

namespace rockcut
{
  namespace material
  {
    namespace
    {
      const char *cone_match_names =
        "outer|inner|plane strain|plane strain zero dilation|none";
    }

    std::string
    to_string(const ConeMatch match)
    {
      switch (match)
        {
          case ConeMatch::outer:
            return "outer";
          case ConeMatch::inner:
            return "inner";
          case ConeMatch::plane_strain:
            return "plane strain";
          case ConeMatch::plane_strain_no_dilation:
            return "plane strain zero dilation";
          default:
            return "none";
        }
    }

    void
    YieldParameters::declare(ParameterHandler &prm)
    {
      prm.enter_subsection("Yield");
      declare_entry(
        prm,
        "Surface",
        "mohr coulomb",
        Patterns::Selection("mohr coulomb|drucker prager"),
        "'mohr coulomb': the Mohr-Coulomb pyramid itself, returned in "
        "principal stresses (exact in triaxial compression and in plane "
        "strain alike, and the one surface that takes 'Softening'). 'drucker "
        "prager': a cone matched to Mohr-Coulomb by 'Cone match' (with "
        "'Friction angle = 0' von Mises). No unit.");
      declare_entry(
        prm,
        "Friction angle",
        "35 deg",
        units::QuantityPattern(
          units::Quantity::angle, 0, 70 * M_PI / 180, false, false),
        "Internal friction angle phi of the Mohr-Coulomb envelope (the peak "
        "angle where the rock softens); for a Drucker-Prager cone the angle "
        "it is matched to (with 'Cone match = none' the Drucker-Prager angle "
        "beta itself). Unit: angle (deg, rad; a bare number is deg).");
      declare_entry(
        prm,
        "Dilation angle",
        "10 deg",
        units::QuantityPattern(
          units::Quantity::angle, 0, 70 * M_PI / 180, false, false),
        "Dilation angle psi of the plastic potential (non-associated flow "
        "when it differs from the friction angle). It is matched like the "
        "friction angle and may not exceed it. Unit: angle (deg, rad; a bare "
        "number is deg).");
      declare_entry(
        prm,
        "Cone match",
        "outer",
        Patterns::Selection(cone_match_names),
        "Drucker-Prager only: how the cone is matched to Mohr-Coulomb: 'outer' "
        "(triaxial compression, tan beta = 6 sin phi/(3 - sin phi)), 'inner' "
        "(triaxial extension, 6 sin phi/(3 + sin phi)), 'plane strain' "
        "(associated flow, sqrt3 sin phi/sqrt(1 + sin^2 phi/3)), 'plane "
        "strain zero dilation' (sqrt3 sin phi), or 'none' (the angles are "
        "beta and psi of the cone in the p-q plane).");
      declare_entry(
        prm,
        "Strength input",
        "UCS",
        Patterns::Selection("UCS|cohesion"),
        "What the strength column of 'Hardening/Table' is: 'UCS', the "
        "uniaxial compressive yield stress sigma_c of the cone, or "
        "'cohesion', the Mohr-Coulomb cohesion c, turned into sigma_c "
        "= 2 c cos(phi)/(1 - sin(phi)) (Mohr-Coulomb) or through the cone "
        "match (Drucker-Prager; not allowed with 'Cone match = none').");
      prm.leave_subsection();
    }

    void
    YieldParameters::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Yield");
      surface             = prm.get("Surface") == "mohr coulomb" ?
                              YieldSurface::mohr_coulomb :
                              YieldSurface::drucker_prager;
      friction_angle      = units::parse_quantity(prm.get("Friction angle"),
                                             units::Quantity::angle);
      dilation_angle      = units::parse_quantity(prm.get("Dilation angle"),
                                             units::Quantity::angle);
      const std::string m = prm.get("Cone match");
      match               = m == "outer"        ? ConeMatch::outer :
                            m == "inner"        ? ConeMatch::inner :
                            m == "plane strain" ? ConeMatch::plane_strain :
                            m == "plane strain zero dilation" ?
                                                  ConeMatch::plane_strain_no_dilation :
                                                  ConeMatch::none;
      strength_input      = prm.get("Strength input") == "UCS" ?
                              StrengthInput::ucs :
                              StrengthInput::cohesion;
      prm.leave_subsection();

      require(dilation_angle <= friction_angle + 1e-14,
              "Material/Yield/Dilation angle",
              "the dilation angle (" +
                units::format_quantity(dilation_angle, units::Quantity::angle) +
                ") may not exceed the friction angle (" +
                units::format_quantity(friction_angle, units::Quantity::angle) +
                "); lower it or raise 'Friction angle'");
      require(!(surface == YieldSurface::drucker_prager &&
                match == ConeMatch::none &&
                strength_input == StrengthInput::cohesion),
              "Material/Yield/Strength input",
              "'cohesion' needs a Mohr-Coulomb match; with 'Cone match = "
              "none' give the strength as 'UCS'");
    }

    double
    mohr_coulomb_sigma_c_per_cohesion(const double angle)
    {
      return 2 * std::cos(angle) / (1 - std::sin(angle));
    }

    std::pair<double, double>
    mohr_coulomb_match(const double angle, const ConeMatch match)
    {
      const double s = std::sin(angle);
      const double c = std::cos(angle);
      switch (match)
        {
          case ConeMatch::outer:
            return {6 * s / (3 - s), 6 * c / (3 - s)};
          case ConeMatch::inner:
            return {6 * s / (3 + s), 6 * c / (3 + s)};
          case ConeMatch::plane_strain:
            {
              const double root = std::sqrt(1 + s * s / 3);
              return {std::sqrt(3.0) * s / root, std::sqrt(3.0) * c / root};
            }
          case ConeMatch::plane_strain_no_dilation:
            return {std::sqrt(3.0) * s, std::sqrt(3.0) * c};
          default:
            return {std::tan(angle), 1.0};
        }
    }

    DruckerPragerCone
    DruckerPragerCone::from_parameters(const YieldParameters &parameters)
    {
      DruckerPragerCone cone;
      const auto        friction =
        mohr_coulomb_match(parameters.friction_angle, parameters.match);
      // The dilation angle is matched with the same rule, so that psi = phi
      // gives associated flow for every match. The zero-dilation plane strain
      // match is defined for psi = 0; there the potential slope is sqrt3 sin.
      const auto dilation =
        mohr_coulomb_match(parameters.dilation_angle, parameters.match);
      cone.tan_beta = friction.first;
      cone.tan_psi  = dilation.first;
      if (parameters.strength_input == StrengthInput::ucs)
        cone.strength_to_sigma_c = 1.0;
      else
        // d = (d/c) c and d = (1 - tan(beta)/3) sigma_c.
        cone.strength_to_sigma_c = friction.second / (1 - cone.tan_beta / 3);
      return cone;
    }
  } // namespace material
} // namespace rockcut
