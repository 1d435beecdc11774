#include <rockcut/calibration/material_fit.h>
#include <rockcut/discrepancy/discrepancy_parameters.h>
#include <rockcut/discrepancy/effect.h>
#include <rockcut/parameters/declare_entry.h>
#include <rockcut/parameters/input_error.h>
#include <rockcut/parameters/units.h>

#include <algorithm>

namespace rockcut
{
  namespace discrepancy
  {
    namespace
    {
      /** The registered effect names as a '|' list. */
      std::string
      effect_names()
      {
        std::string names;
        for (const auto &n : EffectRegistry::names())
          names += (names.empty() ? "" : "|") + n;
        return names;
      }
    } // namespace

    void
    DiscrepancyParameters::declare(ParameterHandler &prm)
    {
      prm.enter_subsection("Discrepancy");
      declare_entry(prm,
                    "Tests file",
                    "",
                    Patterns::Anything(),
                    "tests.csv: one row per test (test_id, kind, "
                    "confinement_Pa, strain_rate_per_s), looked up beside "
                    "the parameter file. See doc/discrepancy.md.");
      declare_entry(prm,
                    "Observations file",
                    "",
                    Patterns::Anything(),
                    "observations.csv, long format (test_id, channel, x, y, "
                    "unit, sigma, block), looked up beside the parameter "
                    "file.");
      declare_entry(prm,
                    "Base parameters",
                    "initial strength",
                    Patterns::List(Patterns::Selection(
                                     calibration::fit_parameter_names()),
                                   1),
                    "Parameters of the base model fitted before any effect "
                    "is tested (names as in 'Calibration/Fitted "
                    "parameters').");
      declare_entry(prm,
                    "Candidate effects",
                    "",
                    Patterns::List(Patterns::Selection(effect_names()), 0),
                    "Effects of the library to test; empty: all of them.");
      declare_entry(prm,
                    "Significance level",
                    "0.01",
                    Patterns::Double(1e-12, 0.5),
                    "Family-wise level of the Holm-corrected one-sided score "
                    "tests, and of the likelihood-ratio acceptance. "
                    "Dimensionless.");
      declare_entry(prm,
                    "Maximum rounds",
                    "6",
                    Patterns::Integer(1, 50),
                    "Largest number of effects added. No unit.");
      declare_entry(prm,
                    "Strain steps",
                    "200",
                    Patterns::Integer(10, 100000),
                    "Strain increments of each simulated triaxial test. No "
                    "unit.");
      declare_entry(
        prm,
        "Characteristic length",
        "1 mm",
        units::QuantityPattern(units::Quantity::length, 0, 10, true),
        "Crack-band length of the material-point runs. Unit: "
        "length.");
      declare_entry(prm,
                    "Reference strain rate",
                    "1e-5",
                    Patterns::Double(1e-12, 1e6),
                    "Strain rate the base model stands for (the rate effect "
                    "scales the strength by 1 + C ln(rate / this)). Unit: "
                    "1/s.");
      declare_entry(prm,
                    "Fit tolerance",
                    "1e-10",
                    Patterns::Double(1e-16, 0.1),
                    "Function and parameter tolerance of each least-squares "
                    "fit (Ceres). Cutting tests make the misfit rough on "
                    "small scales: use about 1e-4 with them, so that a fit "
                    "stops once it no longer gains. Dimensionless.");
      declare_entry(prm,
                    "Refit starts",
                    "all",
                    Patterns::Selection("all|best"),
                    "A refit with a newly named effect starts from the "
                    "current fit with the new parameters at their step, at "
                    "10 % and at 30 % of their upper bound. 'all' fits from "
                    "each start and keeps the best fit; 'best' computes the "
                    "misfit at the three starts (one batch of runs) and "
                    "fits from the lowest only, about three times cheaper "
                    "with cutting tests. No unit.");
      declare_entry(prm,
                    "Cutting realisations",
                    "4",
                    Patterns::Integer(1, 100),
                    "FE cuts per cutting test, their start positions "
                    "staggered evenly over one groove cell; the prediction "
                    "is their mean. Erosion removes whole cells, so one "
                    "cut's window forces depend on where the cells lie "
                    "relative to the cutter; the mean averages that out. "
                    "The cut itself is that of the prm's subsections Rock "
                    "sample, Mesh refinement, Cutter, Contact, Erosion, "
                    "Solver and Loading (a coarse 2D mesh is meant), with "
                    "the back-rake, chamfer, depth of cut and pressure of "
                    "tests.csv. No unit.");
      declare_entry(prm,
                    "Cutting window start",
                    "0.3",
                    Patterns::Double(0, 0.95),
                    "Start of the force window of a cutting test, as a "
                    "fraction of 'Cutter/Cut length' (a fixed window: the "
                    "automatic one moves with the parameters). "
                    "Dimensionless.");
      declare_entry(prm,
                    "Cache runs",
                    "true",
                    Patterns::Bool(),
                    "Keep each forward run in <output directory>/cache, "
                    "keyed by a hash of the base model, the parameters and "
                    "the test, and reuse it.");
      prm.leave_subsection();
    }

    void
    DiscrepancyParameters::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Discrepancy");
      tests_file        = prm.get("Tests file");
      observations_file = prm.get("Observations file");
      base_parameters =
        Utilities::split_string_list(prm.get("Base parameters"));
      candidate_effects =
        Utilities::split_string_list(prm.get("Candidate effects"));
      if (candidate_effects.empty())
        candidate_effects = EffectRegistry::names();
      significance = prm.get_double("Significance level");
      max_rounds   = prm.get_integer("Maximum rounds");
      strain_steps = prm.get_integer("Strain steps");
      characteristic_length =
        units::parse_quantity(prm.get("Characteristic length"),
                              units::Quantity::length);
      reference_rate       = prm.get_double("Reference strain rate");
      cache                = prm.get_bool("Cache runs");
      fit_tolerance        = prm.get_double("Fit tolerance");
      screen_refit_starts  = prm.get("Refit starts") == "best";
      cutting_realisations = prm.get_integer("Cutting realisations");
      cutting_window_start = prm.get_double("Cutting window start");
      prm.leave_subsection();
    }

    void
    SyntheticDataParameters::declare(ParameterHandler &prm)
    {
      prm.enter_subsection("Synthetic data");
      declare_entry(prm,
                    "Tests file",
                    "",
                    Patterns::Anything(),
                    "tests.csv of the tests to simulate, looked up beside "
                    "the parameter file; it is copied to the output.");
      declare_entry(prm,
                    "Hidden effects",
                    "",
                    Patterns::Anything(),
                    "Effects switched on in the 'true' model, as 'name : "
                    "value' pairs separated by commas, each value in the "
                    "unit the discrepancy report uses for the effect's "
                    "parameter (deg for pressure-dependent strength, GPa "
                    "for strain hardening, 1/MPa for tension cut-off, "
                    "dimensionless otherwise). The rock law of subsection "
                    "'Material' is the truth without them.");
      declare_entry(prm,
                    "Points per curve",
                    "25",
                    Patterns::Integer(3, 10000),
                    "Observations per test and channel, at equal axial "
                    "strain intervals. No unit.");
      declare_entry(prm,
                    "Maximum axial strain",
                    "0.01",
                    Patterns::Double(1e-5, 0.5),
                    "Largest axial strain observed. Dimensionless.");
      declare_entry(prm,
                    "Strain steps",
                    "800",
                    Patterns::Integer(10, 1000000),
                    "Strain increments of the simulation; use more than the "
                    "fit's 'Discrepancy/Strain steps' so that the fit does "
                    "not reproduce its own discretisation (no inverse "
                    "crime). No unit.");
      declare_entry(prm,
                    "Stress noise",
                    "1 MPa",
                    units::QuantityPattern(units::Quantity::pressure, 0, 1e10),
                    "Absolute part of the 1-sigma Gaussian noise of the "
                    "deviatoric stress. Unit: pressure.");
      declare_entry(prm,
                    "Relative stress noise",
                    "0.01",
                    Patterns::Double(0, 1),
                    "Relative part (times |q|) of the stress noise. "
                    "Dimensionless.");
      declare_entry(prm,
                    "Volumetric strain noise",
                    "0",
                    Patterns::Double(0, 1),
                    "1-sigma noise of the volumetric strain; 0 leaves the "
                    "volumetric channel out. Dimensionless.");
      declare_entry(prm,
                    "Cutting steps factor",
                    "1",
                    Patterns::Integer(1, 100),
                    "The cut of a cutting test runs this many times "
                    "'Loading/Cut steps'. The synthetic cuts start half a "
                    "realisation spacing from the fit's, so that none of "
                    "them is one of the fit's. Beware: with damage, the "
                    "window forces of an eroding cut change with the step "
                    "size by more than the library's effects (doc/"
                    "discrepancy.md), so a factor above 1 makes data that "
                    "no effect explains. No unit.");
      declare_entry(prm,
                    "Cutting realisations",
                    "8",
                    Patterns::Integer(1, 100),
                    "Staggered cuts whose mean is a cutting test's true "
                    "force (see 'Discrepancy/Cutting realisations'). No "
                    "unit.");
      declare_entry(prm,
                    "Force noise",
                    "10",
                    Patterns::Double(0, 1e9),
                    "Absolute part of the 1-sigma Gaussian noise of the "
                    "window-mean cutting and normal forces. Unit: N (no "
                    "suffix).");
      declare_entry(prm,
                    "Relative force noise",
                    "0.04",
                    Patterns::Double(0, 1),
                    "Relative part (times the force) of the force noise. "
                    "Dimensionless.");
      declare_entry(prm,
                    "Seed",
                    "1",
                    Patterns::Integer(0),
                    "Seed of the noise generator (std::mt19937). No unit.");
      prm.leave_subsection();
    }

    void
    SyntheticDataParameters::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Synthetic data");
      tests_file = prm.get("Tests file");
      hidden_effects.clear();
      const std::vector<std::string> known = EffectRegistry::names();
      for (const std::string &item :
           Utilities::split_string_list(prm.get("Hidden effects"), ','))
        {
          const auto parts = Utilities::split_string_list(item, ':');
          require(parts.size() == 2,
                  "Synthetic data/Hidden effects",
                  "'" + item + "' is not 'name : value'");
          require(std::find(known.begin(), known.end(), parts[0]) !=
                    known.end(),
                  "Synthetic data/Hidden effects",
                  "unknown effect '" + parts[0] +
                    "'; allowed: " + effect_names());
          double value = 0;
          try
            {
              value = std::stod(parts[1]);
            }
          catch (const std::exception &)
            {
              require(false,
                      "Synthetic data/Hidden effects",
                      "'" + parts[1] + "' is not a number");
            }
          require(value >= 0,
                  "Synthetic data/Hidden effects",
                  "the value of '" + parts[0] + "' must be >= 0");
          hidden_effects.emplace_back(parts[0], value);
        }
      points_per_curve      = prm.get_integer("Points per curve");
      max_axial_strain      = prm.get_double("Maximum axial strain");
      strain_steps          = prm.get_integer("Strain steps");
      stress_noise          = units::parse_quantity(prm.get("Stress noise"),
                                           units::Quantity::pressure);
      relative_stress_noise = prm.get_double("Relative stress noise");
      volumetric_noise      = prm.get_double("Volumetric strain noise");
      seed                  = prm.get_integer("Seed");
      cutting_steps_factor  = prm.get_integer("Cutting steps factor");
      cutting_realisations  = prm.get_integer("Cutting realisations");
      force_noise           = prm.get_double("Force noise");
      relative_force_noise  = prm.get_double("Relative force noise");
      prm.leave_subsection();
    }
  } // namespace discrepancy
} // namespace rockcut
