#include <rockcut/material/damage.h>
#include <rockcut/parameters/declare_entry.h>
#include <rockcut/parameters/input_error.h>
#include <rockcut/parameters/units.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace rockcut
{
  namespace material
  {
    namespace
    {
      /**
       * The value of a "Regularisation length": 0 for 'element', else a
       * positive length in m.
       */
      double
      parse_regularisation_length(const std::string &value,
                                  const std::string &entry)
      {
        if (value == "element")
          return 0;
        double length = -1;
        try
          {
            length = units::parse_quantity(value, units::Quantity::length);
          }
        catch (const std::invalid_argument &)
          {}
        require(length > 0,
                entry,
                "'" + value +
                  "' is neither 'element' nor a positive length (e.g. "
                  "'0.15 mm')");
        return length;
      }

      /** Declare the entries of subsection "Tension cut-off". */
      void
      declare_tension_entries(ParameterHandler &prm)
      {
        declare_entry(
          prm,
          "Tensile strength",
          "0",
          units::QuantityPattern(units::Quantity::pressure, 0, 1e10),
          "Rankine cut-off: once the major principal effective stress "
          "(confinement included) reaches f_t, the tensile part of the stress "
          "softens with the tensile damage (crack band). 0 switches the "
          "cut-off off. Needs 'Enable damage = true'. Unit: pressure (Pa, "
          "MPa, GPa, psi; a bare number is Pa).");
        declare_entry(prm,
                      "Tensile fracture energy",
                      "10",
                      units::QuantityPattern(
                        units::Quantity::fracture_energy, 0, 1e8, true, false),
                      "Mode-I fracture energy G_t of the tensile damage. "
                      "Unit: J/m^2 = N/m (a bare number is J/m^2).");
        declare_entry(
          prm,
          "Regularisation length",
          "element",
          Patterns::Anything(),
          "Length L of the tensile failure strain eps_f = 2 G_t/(f_t L). "
          "'element': the element's characteristic length L_e (crack band: "
          "G_t per unit crack area whatever the element size, right for one "
          "crack that opens). A length: a fixed material length, so that "
          "the failure strain and the energy G_t/L per unit volume do not "
          "depend on the mesh. Unit: length (m, mm, in; a bare number is "
          "m).");
      }
    } // namespace

    void
    DamageParameters::declare(ParameterHandler &prm)
    {
      prm.enter_subsection("Damage");
      declare_entry(prm,
                    "Enable damage",
                    "false",
                    Patterns::Bool(),
                    "Whether the rock damages in tension: the tensile part "
                    "of the effective stress (spectral split) is scaled by "
                    "1 - D. Compression is never degraded; compressive "
                    "failure is the softening of subsection 'Softening'. "
                    "No unit.");
      declare_entry(prm,
                    "Maximum damage",
                    "0.99",
                    Patterns::Double(0, 1),
                    "Cap D_max of the tensile damage, in (0, 1]. A cell "
                    "whose damage reaches it while the crack is open "
                    "(major principal effective stress >= 0) fails (see "
                    "subsection Erosion). Dimensionless.");
      declare_entry(prm,
                    "Viscosity",
                    "0",
                    Patterns::Double(0, 1e6),
                    "Viscous regularisation time eta of the damage, as "
                    "ABAQUS offers: dD/dt = (D_t - D)/eta. 0: none. "
                    "Unit: s (no suffix).");
      prm.enter_subsection("Tension cut-off");
      declare_tension_entries(prm);
      prm.leave_subsection();
      prm.leave_subsection();
    }

    void
    DamageParameters::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Damage");
      enabled    = prm.get_bool("Enable damage");
      max_damage = prm.get_double("Maximum damage");
      viscosity  = prm.get_double("Viscosity");
      prm.enter_subsection("Tension cut-off");
      tensile_strength = units::parse_quantity(prm.get("Tensile strength"),
                                               units::Quantity::pressure);
      tensile_fracture_energy =
        units::parse_quantity(prm.get("Tensile fracture energy"),
                              units::Quantity::fracture_energy);
      tensile_regularisation_length = parse_regularisation_length(
        prm.get("Regularisation length"),
        "Material/Damage/Tension cut-off/Regularisation length");
      prm.leave_subsection();
      prm.leave_subsection();

      require(max_damage > 0,
              "Material/Damage/Maximum damage",
              "D_max must lie in (0, 1]; 0 would fail every cell at once");
      require(tensile_strength == 0 || enabled,
              "Material/Damage/Tension cut-off/Tensile strength",
              "the tension cut-off is a damage; set 'Enable damage = true' "
              "or the tensile strength to 0");
    }

    DamageModel::DamageModel(const DamageParameters &parameters,
                             const double            youngs_modulus)
      : parameters(parameters)
      , youngs_modulus(youngs_modulus)
    {}

    double
    DamageModel::failure_strain(const double element_length) const
    {
      // An element too large for its fracture energy would snap back, so
      // its failure strain is kept just above kappa_0 (the dissipation then
      // exceeds G_t: refine the mesh or fix the length).
      const double f_t    = parameters.tensile_strength;
      const double length = parameters.tensile_regularisation_length > 0 ?
                              parameters.tensile_regularisation_length :
                              element_length;
      return std::max(2 * parameters.tensile_fracture_energy / (f_t * length),
                      1.01 * f_t / youngs_modulus);
    }

    double
    DamageModel::tensile_damage(const double kappa,
                                const double major_stress,
                                const double element_length) const
    {
      const double f_t     = parameters.tensile_strength;
      const double kappa_0 = f_t / youngs_modulus;
      if (kappa <= kappa_0)
        return 0;
      const double eps_f = failure_strain(element_length);
      if (kappa >= eps_f || major_stress <= 0)
        return 1;
      const double target = f_t * (eps_f - kappa) / (eps_f - kappa_0);
      return std::clamp(1 - target / major_stress, 0.0, 1.0);
    }

    DamageState
    DamageModel::update(const DamageState           &committed,
                        const SymmetricTensor<2, 3> &effective_stress,
                        const SymmetricTensor<2, 3> &plastic_strain_increment,
                        const double                 element_length,
                        const double                 dt) const
    {
      DamageState state = committed;
      if (!enabled())
        return state;
      const double sigma_1         = eigenvalues(effective_stress)[0];
      state.effective_major_stress = sigma_1;
      // Tensile beyond round-off: a stress held at zero (the free lateral
      // face of a uniaxial test) is not tension.
      if (sigma_1 > 1e-9 * parameters.tensile_strength)
        {
          // The plastic strain opens the crack only once the crack has
          // started (kappa past kappa_0, reached by the stress itself):
          // the dilatant extension of compressive shear, whose major
          // stress sits barely above zero, is no crack opening.
          const double kappa_0 = parameters.tensile_strength / youngs_modulus;
          const bool   cracked = committed.tensile_kappa > kappa_0 ||
                               sigma_1 >= parameters.tensile_strength;
          if (cracked)
            {
              const Tensor<1, 3> n =
                eigenvectors(effective_stress,
                             SymmetricTensorEigenvectorMethod::jacobi)[0]
                  .second;
              state.tensile_plastic_strain +=
                std::max(0.0, n * (plastic_strain_increment * n));
            }
          const double measure =
            sigma_1 / youngs_modulus + state.tensile_plastic_strain;
          if (measure > committed.tensile_kappa)
            {
              state.tensile_kappa = measure;
              state.tensile_damage =
                std::max(committed.tensile_damage,
                         tensile_damage(measure, sigma_1, element_length));
            }
        }
      const double target =
        std::min(parameters.max_damage, state.tensile_damage);
      if (parameters.viscosity > 0 && dt > 0)
        {
          const double r = dt / parameters.viscosity;
          state.damage   = std::max(committed.damage,
                                  (committed.damage + r * target) / (1 + r));
        }
      else
        state.damage = std::max(committed.damage, target);
      return state;
    }

    SymmetricTensor<2, 3>
    DamageModel::degrade(const SymmetricTensor<2, 3> &effective_stress,
                         const double                 damage)
    {
      if (damage <= 0 || eigenvalues(effective_stress)[0] <= 0)
        return effective_stress;
      const auto            pairs  = eigenvectors(effective_stress,
                                      SymmetricTensorEigenvectorMethod::jacobi);
      SymmetricTensor<2, 3> stress = effective_stress;
      for (const auto &pair : pairs)
        if (pair.first > 0)
          stress -= (damage * pair.first) *
                    symmetrize(outer_product(pair.second, pair.second));
      return stress;
    }
  } // namespace material
} // namespace rockcut
