#include <rockcut/parameters/declare_entry.h>
#include <rockcut/parameters/input_error.h>
#include <rockcut/parameters/units.h>
#include <rockcut/study/parametric_study_parameters.h>

#include <cmath>
#include <stdexcept>

namespace rockcut
{
  namespace study
  {
    namespace
    {
      /** Parse a list of quantities; 'sharp' means 0 if allowed. */
      std::vector<double>
      parse_list(const std::string    &text,
                 const units::Quantity quantity,
                 const std::string    &entry,
                 const double          upper,
                 const bool            allow_sharp)
      {
        std::vector<double> values;
        for (const std::string &item : Utilities::split_string_list(text, ','))
          {
            double value = 0;
            if (!(allow_sharp && item == "sharp"))
              {
                try
                  {
                    value = units::parse_quantity(item, quantity);
                  }
                catch (const std::exception &error)
                  {
                    throw InputError(entry + ": '" + item +
                                     "': " + error.what());
                  }
              }
            require(value >= 0 && value < upper,
                    entry,
                    "'" + item + "' is outside [0, " +
                      units::format_quantity(upper, quantity) + ")");
            values.push_back(value);
          }
        require(!values.empty(), entry, "give at least one value");
        return values;
      }
    } // namespace

    std::vector<StudyCase>
    ParametricStudyParameters::cases(
      const unsigned int base_groove_levels,
      const double       base_pressure,
      const double       base_mass_scaling_factor) const
    {
      std::vector<std::pair<double, double>> geometries;
      if (case_list == CaseList::pairs)
        for (unsigned int i = 0; i < chamfer_sizes.size(); ++i)
          geometries.emplace_back(chamfer_sizes[i], back_rake_angles[i]);
      else
        for (const double back_rake : back_rake_angles)
          for (const double chamfer : chamfer_sizes)
            geometries.emplace_back(chamfer, back_rake);
      const std::vector<double> pressures =
        confining_pressures.empty() ? std::vector<double>{base_pressure} :
                                      confining_pressures;
      const std::vector<unsigned int> levels =
        groove_levels.empty() ? std::vector<unsigned int>{base_groove_levels} :
                                groove_levels;
      const std::vector<double> factors =
        mass_scaling_factors.empty() ?
          std::vector<double>{base_mass_scaling_factor} :
          mass_scaling_factors;
      // Each geometry at every pressure, each of those at every level and
      // each of those at every multiple: the levels (or the multiples) of a
      // geometry and pressure in a row.
      std::vector<StudyCase> list;
      for (const auto &[chamfer, back_rake] : geometries)
        for (const double pressure : pressures)
          for (const unsigned int level : levels)
            for (const double factor : factors)
              list.push_back({chamfer, back_rake, level, pressure, factor});
      return list;
    }

    void
    ParametricStudyParameters::declare(ParameterHandler &prm)
    {
      prm.enter_subsection("Parametric study");
      declare_entry(prm,
                    "Chamfer sizes",
                    "0.016 in",
                    Patterns::List(Patterns::Anything(), 1, 100, ","),
                    "Chamfer sizes of the cases, a comma-separated list of "
                    "lengths with units (e.g. 'sharp, 0.010 in, 0.016 in'); "
                    "'sharp' or 0 is a sharp cutter. Each must be below "
                    "'Cutter/Thickness'.");
      declare_entry(prm,
                    "Back rake angles",
                    "20 deg",
                    Patterns::List(Patterns::Anything(), 1, 100, ","),
                    "Back-rake angles of the cases, a comma-separated list "
                    "of angles in [0, 60) deg (e.g. '10 deg, 20 deg, 30 "
                    "deg').");
      declare_entry(prm,
                    "Case list",
                    "product",
                    Patterns::Selection("product|pairs"),
                    "'product': every chamfer with every back-rake (a "
                    "chamfer study lists one back-rake, a back-rake study "
                    "one chamfer); 'pairs': the i-th chamfer with the i-th "
                    "back-rake (both lists of equal length). Either way "
                    "every geometry then runs at every pressure of "
                    "'Confining pressures'.");
      declare_entry(
        prm,
        "Confining pressures",
        "",
        Patterns::List(
          units::QuantityPattern(units::Quantity::pressure, 0, 1e9),
          0,
          100,
          ","),
        "Confining pressures at which every geometry runs, a comma-separated "
        "list of distinct pressures with units (e.g. '0 psi, 1000 psi, 2000 "
        "psi, 3000 psi'), compression positive. Each case sets 'Boundary "
        "conditions/Confining pressure', and with 'Geostatic initial stress' "
        "its rock starts from -p I at that pressure. The cases are the "
        "product of the geometries ('Case list': product or pairs of "
        "chamfers and back-rakes) with the pressures. With two or more "
        "pressures the study writes pressure.csv and figure_pressure.png: "
        "each geometry's MSE against the pressure next to the "
        "corresponding-states lower bound of a Mohr-Coulomb rock, E(p) = "
        "E(p0) (1 + (K_p - 1) p/UCS)/(1 + (K_p - 1) p0/UCS), K_p = (1 + sin "
        "phi)/(1 - sin phi), anchored at the lowest pressure p0 that gave an "
        "MSE (doc/validation.md). Empty: the base run's 'Boundary "
        "conditions/Confining pressure' only. Unit: pressure (Pa, MPa, psi; "
        "a bare number is Pa).");
      declare_entry(prm,
                    "Ranks per case",
                    "0",
                    Patterns::Integer(0, 100000),
                    "MPI ranks of each case. 0: every case uses all ranks, "
                    "one after another. N > 0: the ranks split into groups "
                    "of N (MPI sub-communicators) that run cases "
                    "concurrently; must divide the number of ranks. No "
                    "unit.");
      declare_entry(
        prm,
        "Mesh placements",
        "1",
        Patterns::Integer(1, 1000),
        "Cuts per case, each on the block mesh shifted in depth against the "
        "groove's floor: placement k of N puts a coarse mesh line k/N of a "
        "groove cell below the depth of cut ('Rock sample/Mesh line depth'). "
        "An eroding cut's forces depend on where the floor falls in the "
        "row of cells it cuts (doc/erosion.md, \"Mesh placement\"); a case "
        "then reports the mean over its placements and the standard error "
        "of that mean. 1: the base mesh only, no error. Needs 'Rock "
        "sample/Mesh source = block' when above 1. No unit.");
      declare_entry(
        prm,
        "Groove refinement levels",
        "",
        Patterns::List(Patterns::Integer(0, 12), 0, 12, ","),
        "Groove refinement levels at which every geometry runs, a "
        "comma-separated list of increasing integers (e.g. '2, 3'); each "
        "replaces 'Mesh refinement/Groove refinement levels' of the base "
        "run. With two or more, successive levels of each geometry are "
        "compared in objectivity.csv (changes of the MSE, Fc and Fn with "
        "their standard errors from the mesh placements). Empty: the base "
        "run's level only. No unit.");
      declare_entry(
        prm,
        "Mass scaling factors",
        "",
        Patterns::List(
          units::QuantityPattern(units::Quantity::dimensionless, 0, 1e4),
          0,
          20,
          ","),
        "Mass-scaling multiples at which every geometry runs, a "
        "comma-separated list of strictly decreasing numbers above 0 (e.g. "
        "'35, 17.5, 8.75'); each replaces 'Solver/Explicit/Target time step "
        "factor' of the base run (and sets its 'Target time step' to 0). "
        "With two or more, successive multiples of each geometry are "
        "compared in mass_scaling.csv: a cut converged in the mass scaling "
        "changes its MSE by less than 'Objectivity tolerance' when the "
        "multiple is lowered (the added density of the smallest cells falls "
        "with its square, and 1 adds none). Explicit runs only; not "
        "together with 'Groove refinement levels'. Empty: the base run's "
        "mass scaling only. Dimensionless.");
      declare_entry(prm,
                    "Scale cut steps",
                    "true",
                    Patterns::Bool(),
                    "Whether a case at groove level L gets 'Loading/Cut "
                    "steps' times 2^(L - B), B the base run's 'Mesh "
                    "refinement/Groove refinement levels', so that every "
                    "level cuts the same fraction of a groove cell per step "
                    "(an eroding cut's forces depend on the step per cell, "
                    "doc/erosion.md). No unit.");
      declare_entry(prm,
                    "Objectivity tolerance",
                    "10",
                    Patterns::Double(0, 1000),
                    "Largest change of the mean MSE between two successive "
                    "groove levels that counts as mesh-objective, in "
                    "percent. objectivity.csv calls a pair 'objective' when "
                    "the change plus twice its standard error is below it, "
                    "'not objective' when the change minus twice its "
                    "standard error is above it, and 'undecided' otherwise. "
                    "Unit: percent.");
      prm.leave_subsection();
    }

    void
    ParametricStudyParameters::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Parametric study");
      chamfer_sizes    = parse_list(prm.get("Chamfer sizes"),
                                 units::Quantity::length,
                                 "Parametric study/Chamfer sizes",
                                 1,
                                 true);
      back_rake_angles = parse_list(prm.get("Back rake angles"),
                                    units::Quantity::angle,
                                    "Parametric study/Back rake angles",
                                    M_PI / 3,
                                    false);
      case_list =
        prm.get("Case list") == "pairs" ? CaseList::pairs : CaseList::product;
      confining_pressures.clear();
      for (const std::string &item :
           Utilities::split_string_list(prm.get("Confining pressures"), ','))
        confining_pressures.push_back(
          units::parse_quantity(item, units::Quantity::pressure));
      ranks_per_case  = prm.get_integer("Ranks per case");
      mesh_placements = prm.get_integer("Mesh placements");
      groove_levels.clear();
      for (const std::string &item :
           Utilities::split_string_list(prm.get("Groove refinement levels"),
                                        ','))
        groove_levels.push_back(Utilities::string_to_int(item));
      mass_scaling_factors.clear();
      for (const std::string &item :
           Utilities::split_string_list(prm.get("Mass scaling factors"), ','))
        mass_scaling_factors.push_back(
          units::parse_quantity(item, units::Quantity::dimensionless));
      scale_cut_steps       = prm.get_bool("Scale cut steps");
      objectivity_tolerance = prm.get_double("Objectivity tolerance") / 100;
      prm.leave_subsection();
      for (unsigned int i = 1; i < groove_levels.size(); ++i)
        require(groove_levels[i] > groove_levels[i - 1],
                "Parametric study/Groove refinement levels",
                "the levels must increase strictly (e.g. '2, 3'); got " +
                  std::to_string(groove_levels[i - 1]) + " before " +
                  std::to_string(groove_levels[i]));
      for (unsigned int i = 0; i < mass_scaling_factors.size(); ++i)
        require(mass_scaling_factors[i] > 0 &&
                  (i == 0 ||
                   mass_scaling_factors[i] < mass_scaling_factors[i - 1]),
                "Parametric study/Mass scaling factors",
                "the multiples must be above 0 and decrease strictly (e.g. "
                "'35, 17.5, 8.75')");
      require(mass_scaling_factors.empty() || groove_levels.empty(),
              "Parametric study/Mass scaling factors",
              "give either it or 'Groove refinement levels', not both (a "
              "study converges in one of the two at a time)");
      for (unsigned int i = 0; i < confining_pressures.size(); ++i)
        for (unsigned int j = 0; j < i; ++j)
          require(std::abs(confining_pressures[i] - confining_pressures[j]) >
                    1e-9 * confining_pressures[i],
                  "Parametric study/Confining pressures",
                  "each pressure may appear once; " +
                    units::format_quantity(confining_pressures[i],
                                           units::Quantity::pressure) +
                    " is listed twice");
      require(case_list == CaseList::product ||
                chamfer_sizes.size() == back_rake_angles.size(),
              "Parametric study/Case list",
              "'pairs' needs as many chamfer sizes as back-rake angles; give "
              "lists of equal length or use 'product'");
    }
  } // namespace study
} // namespace rockcut
