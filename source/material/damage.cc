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
      /** Declare the entries of the ductile damage. */
      void
      declare_ductile_entries(ParameterHandler &prm)
      {
        declare_entry(prm,
                      "Enable damage",
                      "false",
                      Patterns::Bool(),
                      "Whether the rock damages (elasticity degradation, "
                      "sigma = (1 - D) sigma_effective). No unit.");
        declare_entry(
          prm,
          "Initiation fraction",
          "0.5",
          Patterns::Double(0, 1),
          "Damage starts where the hardening curve reaches sigma_y0 + f "
          "(sigma_u - sigma_y0), sigma_y0 the initial yield and sigma_u the "
          "ultimate (largest) strength of the table; 0.5 is the midpoint of "
          "Aubertin & Simon (1997) that the paper uses. Dimensionless.");
        declare_entry(
          prm,
          "Initiation triaxiality table",
          "",
          units::TablePattern(units::Quantity::dimensionless, 0, 1e3, true),
          "Optional 'triaxiality : factor' pairs that scale the initiation "
          "strain with the stress triaxiality -p/q (negative in compression; "
          "-1/3 in uniaxial compression), interpolated linearly and held "
          "constant beyond the ends. Empty: no dependence. Dimensionless.");
        declare_entry(prm,
                      "Evolution",
                      "linear",
                      Patterns::Selection("linear|exponential"),
                      "Softening after initiation in the plastic "
                      "displacement u = L_e (eps_p - eps_i): linear, "
                      "sigma = sigma_i (1 - u/u_f) with u_f = 2 G_f/sigma_i, "
                      "or exponential, sigma = sigma_i exp(-sigma_i u/G_f). "
                      "No unit.");
        declare_entry(
          prm,
          "Fracture energy",
          "100",
          units::QuantityPattern(
            units::Quantity::fracture_energy, 0, 1e8, true, false),
          "Energy G_f dissipated by the ductile damage per unit crack area; "
          "with the element length L_e it regularises the softening. Unit: "
          "J/m^2 = N/m (also N/mm, kJ/m^2; a bare number is J/m^2).");
        declare_entry(
          prm,
          "Regularisation length",
          "element",
          Patterns::Anything(),
          "Length L of the plastic displacement u = L (eps_p - eps_i) of the "
          "ductile damage. 'element': the element's characteristic length "
          "L_e (crack band, as ABAQUS' ductile damage: G_f per unit crack "
          "area whatever the element size). A length: a fixed material "
          "length, so that the failure strain and the energy G_f/L per unit "
          "volume do not depend on the mesh (what an eroding cut needs, "
          "where every cell in the cutter's path fails; see doc/erosion.md). "
          "Unit: length (m, mm, in; a bare number is m).");
        declare_entry(prm,
                      "Maximum damage",
                      "0.99",
                      Patterns::Double(0, 1),
                      "Cap D_max of the damage, in (0, 1]. A cell whose "
                      "damage reaches it fails (see subsection Erosion). "
                      "Dimensionless.");
        declare_entry(prm,
                      "Viscosity",
                      "0",
                      Patterns::Double(0, 1e6),
                      "Viscous regularisation time eta of the damage, as "
                      "ABAQUS offers: dD_v/dt = (D - D_v)/eta. 0: none. "
                      "Unit: s (no suffix).");
      }

      /**
       * The value of "Regularisation length": 0 for 'element', else a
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

      /**
       * The length that turns a damage's strain into a displacement: the
       * fixed @p regularisation_length where it is set (> 0), else the
       * element's @p element_length (crack band).
       */
      double
      damage_length(const double regularisation_length,
                    const double element_length)
      {
        return regularisation_length > 0 ? regularisation_length :
                                           element_length;
      }
    } // namespace

    void
    DamageParameters::declare(ParameterHandler &prm)
    {
      prm.enter_subsection("Damage");
      declare_ductile_entries(prm);
      prm.enter_subsection("Tension cut-off");
      declare_entry(
        prm,
        "Tensile strength",
        "0",
        units::QuantityPattern(units::Quantity::pressure, 0, 1e10),
        "Rankine cut-off: once the effective major principal stress reaches "
        "f_t the rock softens in tension with its own damage (crack band). "
        "0 switches the cut-off off. Needs 'Enable damage = true'. Unit: "
        "pressure (Pa, MPa, GPa, psi; a bare number is Pa).");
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
        "crack that opens). A length: a fixed material length, so that the "
        "failure strain and the energy G_t/L per unit volume do not depend "
        "on the mesh (as the ductile damage's 'Regularisation length', for "
        "cuts that erode every cell that fails). Unit: length (m, mm, in; a "
        "bare number is m).");
      prm.leave_subsection();
      prm.leave_subsection();
    }

    void
    DamageParameters::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Damage");
      enabled             = prm.get_bool("Enable damage");
      initiation_fraction = prm.get_double("Initiation fraction");
      triaxiality_table =
        units::parse_table(prm.get("Initiation triaxiality table"),
                           units::Quantity::dimensionless);
      evolution       = prm.get("Evolution") == "linear" ?
                          DamageEvolution::linear :
                          DamageEvolution::exponential;
      fracture_energy = units::parse_quantity(prm.get("Fracture energy"),
                                              units::Quantity::fracture_energy);
      max_damage      = prm.get_double("Maximum damage");
      regularisation_length =
        parse_regularisation_length(prm.get("Regularisation length"),
                                    "Material/Damage/Regularisation length");
      viscosity = prm.get_double("Viscosity");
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
      for (unsigned int i = 1; i < triaxiality_table.size(); ++i)
        require(triaxiality_table[i].first > triaxiality_table[i - 1].first,
                "Material/Damage/Initiation triaxiality table",
                "the triaxiality must increase strictly from pair to pair");
      for (const auto &pair : triaxiality_table)
        require(pair.second > 0,
                "Material/Damage/Initiation triaxiality table",
                "every factor must be positive");
      require(tensile_strength == 0 || enabled,
              "Material/Damage/Tension cut-off/Tensile strength",
              "the tension cut-off is a damage; set 'Enable damage = true' "
              "or the tensile strength to 0");
    }

    DamageModel::DamageModel(const DamageParameters &parameters,
                             const HardeningTable   &sigma_c_table,
                             const double            youngs_modulus)
      : parameters(parameters)
      , sigma_c(sigma_c_table)
      , youngs_modulus(youngs_modulus)
    {
      // The first plastic strain at which sigma_c reaches the initiation
      // stress (the table may soften after its peak).
      const double sigma_0 = sigma_c.initial_value();
      sigma_i              = sigma_0 + parameters.initiation_fraction *
                            (sigma_c.maximum_value() - sigma_0);
      const auto &points = sigma_c.data();
      strain_i           = 0;
      for (unsigned int k = 1; k < points.size(); ++k)
        if (points[k].second >= sigma_i)
          {
            const double rise = points[k].second - points[k - 1].second;
            const double t =
              rise > 0 ? (sigma_i - points[k - 1].second) / rise : 1.0;
            strain_i =
              points[k - 1].first +
              std::clamp(t, 0.0, 1.0) * (points[k].first - points[k - 1].first);
            break;
          }
    }

    double
    DamageModel::initiation_strain(const double triaxiality) const
    {
      const auto &table = parameters.triaxiality_table;
      if (table.empty())
        return strain_i;
      if (triaxiality <= table.front().first)
        return strain_i * table.front().second;
      if (triaxiality >= table.back().first)
        return strain_i * table.back().second;
      for (unsigned int k = 1; k < table.size(); ++k)
        if (triaxiality < table[k].first)
          {
            const double t = (triaxiality - table[k - 1].first) /
                             (table[k].first - table[k - 1].first);
            return strain_i *
                   ((1 - t) * table[k - 1].second + t * table[k].second);
          }
      return strain_i * table.back().second;
    }

    double
    DamageModel::ductile_damage(const double eq_plastic_strain,
                                const double initiation,
                                const double element_length) const
    {
      const double u =
        damage_length(parameters.regularisation_length, element_length) *
        (eq_plastic_strain - initiation);
      if (u <= 0)
        return 0;
      // The softening starts from the strength at the initiation strain
      // actually reached (a triaxiality table moves it away from
      // epsilon_i), so that the damage is continuous at initiation.
      const double g         = parameters.fracture_energy;
      const double start     = sigma_c.value(initiation);
      const double softened  = parameters.evolution == DamageEvolution::linear ?
                                 std::max(0.0, 1 - u * start / (2 * g)) :
                                 std::exp(-start * u / g);
      const double effective = sigma_c.value(eq_plastic_strain);
      return std::clamp(1 - start * softened / effective, 0.0, 1.0);
    }

    double
    DamageModel::tensile_damage(const double kappa,
                                const double effective_major_stress,
                                const double element_length) const
    {
      const double f_t = parameters.tensile_strength;
      if (f_t == 0)
        return 0;
      const double kappa_0 = f_t / youngs_modulus;
      if (kappa <= kappa_0)
        return 0;
      // Crack band (or a fixed length); an element too large for its
      // fracture energy would snap back, so its failure strain is kept just
      // above kappa_0 (the dissipation then exceeds G_t: refine the mesh).
      const double length =
        damage_length(parameters.tensile_regularisation_length, element_length);
      const double eps_f =
        std::max(2 * parameters.tensile_fracture_energy / (f_t * length),
                 1.01 * kappa_0);
      if (kappa >= eps_f || effective_major_stress <= 0)
        return 1;
      const double target = f_t * (eps_f - kappa) / (eps_f - kappa_0);
      return std::clamp(1 - target / effective_major_stress, 0.0, 1.0);
    }

    DamageState
    DamageModel::update(const DamageState           &committed,
                        const SymmetricTensor<2, 3> &effective_stress,
                        const SymmetricTensor<2, 3> &plastic_strain,
                        const double                 eq_plastic_strain,
                        const double                 element_length,
                        const double                 dt) const
    {
      DamageState state = committed;
      if (!parameters.enabled)
        return state;

      const double                p           = -trace(effective_stress) / 3;
      const SymmetricTensor<2, 3> s           = deviator(effective_stress);
      const double                q           = std::sqrt(1.5 * (s * s));
      const double                triaxiality = q > 0 ? -p / q : 0;
      const double                initiation  = initiation_strain(triaxiality);
      // Once initiated, damage never heals: the initiation strain is the one
      // reached first, and the damage is monotone.
      state.initiated = committed.initiated || eq_plastic_strain > initiation;
      state.ductile_damage =
        std::max(committed.ductile_damage,
                 ductile_damage(eq_plastic_strain, initiation, element_length));

      if (parameters.tensile_strength > 0)
        {
          const double major_stress = eigenvalues(effective_stress)[0];
          const double major_strain = eigenvalues(SymmetricTensor<2, 3>(
            effective_stress / youngs_modulus + plastic_strain))[0];
          state.tensile_kappa = std::max(committed.tensile_kappa, major_strain);
          // Damage grows only while the point is loaded in tension.
          if (major_strain >= committed.tensile_kappa && major_stress > 0)
            state.tensile_damage = std::max(committed.tensile_damage,
                                            tensile_damage(state.tensile_kappa,
                                                           major_stress,
                                                           element_length));
        }

      const double target =
        state.rate_independent_damage(parameters.max_damage);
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
  } // namespace material
} // namespace rockcut
