#include <rockcut/material/rock_material.h>
#include <rockcut/parameters/declare_entry.h>
#include <rockcut/parameters/input_error.h>
#include <rockcut/parameters/units.h>

#include <cmath>

namespace rockcut
{
  namespace material
  {
    void
    MaterialParameters::declare(ParameterHandler &prm)
    {
      prm.enter_subsection("Material");
      declare_entry(prm,
                    "Name",
                    "rock",
                    Patterns::Anything(),
                    "A label for the material set, written to the "
                    "summary. No unit.");
      declare_entry(prm,
                    "Density",
                    "2680",
                    units::QuantityPattern(
                      units::Quantity::density, 100, 30000, false, false),
                    "Mass density of the rock (the inertia of explicit "
                    "runs; reported). Unit: kg/m^3 (also g/cm^3; a bare "
                    "number is kg/m^3).");
      ElasticityParameters::declare(prm);
      YieldParameters::declare(prm);
      HardeningParameters::declare(prm);
      SofteningParameters::declare(prm);
      DamageParameters::declare(prm);
      prm.enter_subsection("Viscosity");
      declare_entry(
        prm,
        "Relaxation time",
        "0",
        Patterns::Double(0, 1e6),
        "Relaxation time eta of Duvaut-Lions viscoplasticity: over a time "
        "increment dt the stress relaxes from the elastic trial state towards "
        "the rate-independent return with weight (dt/eta)/(1 + dt/eta). It "
        "adds a rate effect (viscous overstress) and keeps the Newton matrix "
        "regular where the cone softens or reaches its apex. 0 gives "
        "rate-independent plasticity. The time increment is the cutter's "
        "travel over 'Loading/Cutter speed'. Unit: s (no suffix).");
      prm.leave_subsection();
      prm.leave_subsection();
    }

    void
    MaterialParameters::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Material");
      name = prm.get("Name");
      density =
        units::parse_quantity(prm.get("Density"), units::Quantity::density);
      elasticity.parse(prm);
      yield.parse(prm);
      hardening.parse(prm);
      softening.parse(prm);
      damage.parse(prm);
      prm.enter_subsection("Viscosity");
      relaxation_time = prm.get_double("Relaxation time");
      prm.leave_subsection();
      prm.leave_subsection();

      check_consistency();
    }

    void
    MaterialParameters::check_consistency() const
    {
      const IsotropicElasticity elastic(elasticity);
      const double              G = elastic.shear_modulus();
      const double              K = elastic.bulk_modulus();
      if (yield.surface == YieldSurface::drucker_prager)
        {
          require(!softening.enabled,
                  "Material/Softening/Enable softening",
                  "softening needs 'Material/Yield/Surface = mohr coulomb'");
          // The consistency condition needs 3G + k_beta k_psi H > 0.
          const DruckerPragerCone cone =
            DruckerPragerCone::from_parameters(yield);
          const double min_slope =
            HardeningTable(hardening.table).minimum_slope() *
            cone.strength_to_sigma_c;
          const double limit =
            -(3 * G + K * cone.tan_beta * cone.tan_psi) /
            ((1 - cone.tan_beta / 3) * (1 - cone.tan_psi / 3));
          require(min_slope > limit,
                  "Material/Hardening/Table",
                  "the steepest softening slope (" +
                    units::format_quantity(min_slope,
                                           units::Quantity::pressure) +
                    " per unit plastic strain) makes the return mapping snap "
                    "back (the limit is " +
                    units::format_quantity(limit, units::Quantity::pressure) +
                    "); spread the softening over a larger strain");
          return;
        }
      const StrengthModel strength = make_strength_model(*this);
      require(softening.residual_friction_angle <= yield.friction_angle + 1e-14,
              "Material/Softening/Residual friction angle",
              "the residual friction angle may not exceed the peak "
              "'Material/Yield/Friction angle'");
      require(!softening.enabled ||
                strength.residual_sigma_c() <=
                  strength.table().data().back().second * (1 + 1e-12),
              "Material/Softening/Residual strength",
              "the residual strength may not exceed the table's last value");
      // The main plane's consistency condition needs
      // 4G + 4 sin(phi) sin(psi) (K + G/3) + (1 - sin phi)(1 - sin psi) H > 0.
      const double s_phi     = std::sin(yield.friction_angle);
      const double s_psi     = std::sin(yield.dilation_angle);
      double       min_slope = strength.table().minimum_slope();
      if (softening.enabled)
        min_slope = std::min(min_slope,
                             (strength.residual_sigma_c() -
                              strength.table().data().back().second) /
                               softening.softening_strain);
      const double limit = -(4 * G + 4 * s_phi * s_psi * (K + G / 3)) /
                           ((1 - s_phi) * (1 - s_psi));
      require(min_slope > limit,
              softening.enabled ? "Material/Softening/Softening strain" :
                                  "Material/Hardening/Table",
              "the steepest softening slope (" +
                units::format_quantity(min_slope, units::Quantity::pressure) +
                " per unit plastic strain) makes the return mapping snap back "
                "(the limit is " +
                units::format_quantity(limit, units::Quantity::pressure) +
                "); spread the softening over a larger strain");
    }

    DruckerPragerPlasticity
    make_drucker_prager(const MaterialParameters &parameters)
    {
      const DruckerPragerCone cone =
        DruckerPragerCone::from_parameters(parameters.yield);
      return DruckerPragerPlasticity(IsotropicElasticity(parameters.elasticity),
                                     cone,
                                     HardeningTable(parameters.hardening.table)
                                       .scaled(cone.strength_to_sigma_c),
                                     parameters.relaxation_time);
    }

    StrengthModel
    make_strength_model(const MaterialParameters &parameters)
    {
      const auto  &yield          = parameters.yield;
      const auto  &softening      = parameters.softening;
      const double residual_angle = softening.residual_friction_angle >= 0 ?
                                      softening.residual_friction_angle :
                                      yield.friction_angle;
      const bool   cohesion = yield.strength_input == StrengthInput::cohesion;
      const double to_sigma_c =
        cohesion ? mohr_coulomb_sigma_c_per_cohesion(yield.friction_angle) : 1;
      const double residual_to_sigma_c =
        cohesion ? mohr_coulomb_sigma_c_per_cohesion(residual_angle) : 1;
      return StrengthModel(
        HardeningTable(parameters.hardening.table).scaled(to_sigma_c),
        yield.friction_angle,
        yield.dilation_angle,
        softening.residual_strength * residual_to_sigma_c,
        softening);
    }

    std::shared_ptr<const PlasticityModel>
    make_plasticity_model(const MaterialParameters &parameters)
    {
      if (parameters.yield.surface == YieldSurface::drucker_prager)
        return std::make_shared<DruckerPragerPlasticity>(
          make_drucker_prager(parameters));
      return std::make_shared<MohrCoulombPlasticity>(
        IsotropicElasticity(parameters.elasticity),
        make_strength_model(parameters),
        parameters.relaxation_time);
    }

    RockLaw
    make_rock_law(const MaterialParameters &parameters)
    {
      const auto plasticity = make_plasticity_model(parameters);
      if (!parameters.damage.enabled)
        return RockLaw(plasticity);
      return RockLaw(plasticity,
                     DamageModel(parameters.damage,
                                 plasticity->elasticity().youngs_modulus()));
    }
  } // namespace material
} // namespace rockcut
