#include <rockcut/material/softening.h>
#include <rockcut/parameters/declare_entry.h>
#include <rockcut/parameters/input_error.h>
#include <rockcut/parameters/units.h>

#include <algorithm>
#include <cmath>

namespace rockcut
{
  namespace material
  {
    void
    SofteningParameters::declare(ParameterHandler &prm)
    {
      prm.enter_subsection("Softening");
      declare_entry(prm,
                    "Enable softening",
                    "false",
                    Patterns::Bool(),
                    "Whether the strength softens past the end of "
                    "'Hardening/Table' towards a residual frictional "
                    "strength (compressive failure with the friction kept; "
                    "Mohr-Coulomb surface only). No unit.");
      declare_entry(
        prm,
        "Residual strength",
        "0",
        units::QuantityPattern(units::Quantity::pressure, 0, 1e10),
        "The residual value of the table's strength (UCS or cohesion, as "
        "'Yield/Strength input' says) that the softening reaches: 0 for a "
        "cohesionless crushed rock. Unit: pressure (Pa, MPa, psi; a bare "
        "number is Pa).");
      declare_entry(
        prm,
        "Residual friction angle",
        "peak",
        Patterns::Anything(),
        "The friction angle of the fully softened (crushed) rock, reached "
        "together with the residual strength; 'peak' keeps the peak "
        "'Yield/Friction angle'. It may not exceed the peak angle. Unit: "
        "angle (deg, rad; a bare number is deg).");
      declare_entry(
        prm,
        "Softening strain",
        "0.05",
        Patterns::Double(0, 100),
        "De_0: the equivalent plastic strain over which the strength falls "
        "from the table's end to the residual at zero mean pressure. It is a "
        "strain over a band of material, so it fixes the softening energy "
        "per unit volume whatever the mesh. Dimensionless.");
      declare_entry(prm,
                    "Ductility pressure",
                    "0",
                    units::QuantityPattern(units::Quantity::pressure, 0, 1e12),
                    "p_d: the softening strain grows with the mean "
                    "pressure p as De_0 (1 + p/p_d), the brittle-ductile "
                    "transition of rock under confinement. 0: no pressure "
                    "dependence. Unit: pressure (Pa, MPa, psi; a bare "
                    "number is Pa).");
      declare_entry(prm,
                    "Dilatancy decay strain",
                    "0",
                    Patterns::Double(0, 100),
                    "eps_psi: past the table's end the dilatancy decays to "
                    "a critical state as tan(psi) = tan(psi_0) exp(-(kappa "
                    "- kappa_end)/eps_psi). 0: no decay. Dimensionless.");
      declare_entry(
        prm,
        "Softening band width",
        "0 mm",
        units::QuantityPattern(units::Quantity::length, 0, 1.0),
        "L: the band width over which 'Softening strain' is given. A "
        "compressive (shear) band localises in one row of cells, so in a "
        "cutting run a cell of size h < L softens over De_0 L/h (a crack "
        "band, Pietruszczak and Mroz 1981): a band of one cell dissipates "
        "the same crushing energy per unit area on any finer mesh, as the "
        "tensile crack band does. Larger cells, and the material-point and "
        "triaxial drivers, keep De_0 (a steeper softening could snap "
        "back). 0: De_0 in every cell. Unit: length.");
      prm.leave_subsection();
    }

    void
    SofteningParameters::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Softening");
      enabled           = prm.get_bool("Enable softening");
      residual_strength = units::parse_quantity(prm.get("Residual strength"),
                                                units::Quantity::pressure);
      const std::string angle = prm.get("Residual friction angle");
      residual_friction_angle = -1;
      if (angle != "peak")
        {
          try
            {
              residual_friction_angle =
                units::parse_quantity(angle, units::Quantity::angle);
            }
          catch (const std::invalid_argument &)
            {}
          require(residual_friction_angle >= 0 &&
                    residual_friction_angle < M_PI / 2,
                  "Material/Softening/Residual friction angle",
                  "'" + angle +
                    "' is neither 'peak' nor an angle in [0, 90) deg (e.g. "
                    "'33 deg')");
        }
      softening_strain   = prm.get_double("Softening strain");
      ductility_pressure = units::parse_quantity(prm.get("Ductility pressure"),
                                                 units::Quantity::pressure);
      dilatancy_decay_strain = prm.get_double("Dilatancy decay strain");
      band_width = units::parse_quantity(prm.get("Softening band width"),
                                         units::Quantity::length);
      prm.leave_subsection();
      require(!enabled || softening_strain > 0,
              "Material/Softening/Softening strain",
              "the softening strain must be positive when softening is "
              "enabled (0 would drop the strength at once)");
    }

    StrengthModel::StrengthModel(const HardeningTable      &sigma_c_table,
                                 const double               friction_angle,
                                 const double               dilation_angle,
                                 const double               residual_sigma_c,
                                 const SofteningParameters &softening)
      : sigma_c(sigma_c_table)
      , parameters(softening)
      , kappa_end(sigma_c_table.data().back().first)
      , sigma_end(sigma_c_table.data().back().second)
      , sigma_r(softening.enabled ? residual_sigma_c : sigma_end)
      , sin_phi_peak(std::sin(friction_angle))
      , sin_phi_r(softening.enabled && softening.residual_friction_angle >= 0 ?
                    std::sin(softening.residual_friction_angle) :
                    sin_phi_peak)
      , tan_psi_0(std::tan(dilation_angle))
    {}

    Strength
    StrengthModel::at(const double kappa,
                      const double pressure,
                      const double committed_softening,
                      const double band_factor) const
    {
      Strength strength;
      if (!parameters.enabled || kappa <= kappa_end)
        {
          strength.softening = committed_softening;
          strength.sigma_c   = sigma_c.value(kappa);
          strength.sin_phi   = sin_phi_peak;
          if (committed_softening > 0)
            {
              strength.sigma_c =
                sigma_end + (sigma_r - sigma_end) * committed_softening;
              strength.sin_phi =
                sin_phi_peak + (sin_phi_r - sin_phi_peak) * committed_softening;
            }
          return strength;
        }
      const double ductility =
        parameters.ductility_pressure > 0 ?
          1 + std::max(pressure, 0.0) / parameters.ductility_pressure :
          1.0;
      const double s =
        std::max(committed_softening,
                 std::min(1.0,
                          (kappa - kappa_end) /
                            (parameters.softening_strain * ductility *
                             band_factor)));
      strength.softening = s;
      strength.sigma_c   = sigma_end + (sigma_r - sigma_end) * s;
      strength.sin_phi   = sin_phi_peak + (sin_phi_r - sin_phi_peak) * s;
      return strength;
    }

    double
    StrengthModel::sin_psi(const double kappa) const
    {
      double tan_psi = tan_psi_0;
      if (parameters.enabled && parameters.dilatancy_decay_strain > 0 &&
          kappa > kappa_end)
        tan_psi *=
          std::exp(-(kappa - kappa_end) / parameters.dilatancy_decay_strain);
      return std::sin(std::atan(tan_psi));
    }
  } // namespace material
} // namespace rockcut
