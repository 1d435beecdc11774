#include <rockcut/parameters/declare_entry.h>
#include <rockcut/parameters/input_error.h>
#include <rockcut/parameters/units.h>
#include <rockcut/study/parametric_study_parameters.h>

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
    ParametricStudyParameters::cases() const
    {
      std::vector<StudyCase> list;
      if (case_list == CaseList::pairs)
        for (unsigned int i = 0; i < chamfer_sizes.size(); ++i)
          list.push_back({chamfer_sizes[i], back_rake_angles[i]});
      else
        for (const double back_rake : back_rake_angles)
          for (const double chamfer : chamfer_sizes)
            list.push_back({chamfer, back_rake});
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
                    "back-rake (both lists of equal length).");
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
      ranks_per_case  = prm.get_integer("Ranks per case");
      mesh_placements = prm.get_integer("Mesh placements");
      prm.leave_subsection();
      require(case_list == CaseList::product ||
                chamfer_sizes.size() == back_rake_angles.size(),
              "Parametric study/Case list",
              "'pairs' needs as many chamfer sizes as back-rake angles; give "
              "lists of equal length or use 'product'");
    }
  } // namespace study
} // namespace rockcut
