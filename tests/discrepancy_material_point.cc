// The discrepancy workflow end to end on triaxial data made by
// 'Simulation type = synthetic data' (4 tests at 0-35 MPa, 25 strains each,
// 800 strain steps against the fit's 200, noise 1 MPa + 1 %), fitted by
// 'Simulation type = discrepancy' with one base parameter (the initial
// strength) and the whole effect library:
//  - negative control: nothing hidden gives no effect and chi2/nu within
//    its band; with every test at one strain rate the rate effect is
//    NOT TESTABLE;
//  - single effects: softening, pressure-dependent strength, hardening and
//    rate dependence (tests at two rates), each hidden alone, are named
//    first, the final set is exactly that effect, and its value is
//    recovered within 3 standard errors;
//  - pair: softening with pressure-dependent strength gives both, and
//    softening with the ductility that needs it gives both in that order;
//    the tension cut-off, with no tension in these tests, is NOT TESTABLE;
//  - the run cache: the softening case run again makes no forward run and
//    gives the same fit;
//  - decoy: a Poisson's ratio of 0.35 in the truth (not a base parameter,
//    not in the library), seen in the volumetric strain, gives UNEXPLAINED
//    and names nothing.
#include <rockcut/discrepancy/discrepancy_run.h>
#include <rockcut/discrepancy/observations.h>
#include <rockcut/parameters/run_parameters.h>

#include <fstream>

#include "rockcut_tests.h"

using namespace rockcut;

namespace
{
  const std::string material = R"(
subsection Material
  subsection Elasticity
    set Young's modulus = 40 GPa
    set Poisson's ratio = 0.25
  end
  subsection Yield
    set Friction angle = 30 deg
    set Dilation angle = 10 deg
  end
  subsection Hardening
    set Table = 0 : 70 MPa, 0.002 : 90 MPa, 0.006 : 100 MPa
  end
  subsection Softening
    set Softening strain = 0.01
  end
  subsection Damage
    set Enable damage = false
  end
end
)";

  /** A case: what is hidden, at which rates, what else differs. */
  struct Case
  {
    std::string                                 name;
    std::string                                 hidden;
    std::vector<std::pair<std::string, double>> expected;
    bool                                        two_rates = false;
    std::string                                 truth_override;
    double                                      volumetric_noise = 0;
  };

  /** Make the data of @p c and run the workflow on them. */
  discrepancy::WorkflowResult
  run_case(const Case &c)
  {
    std::vector<discrepancy::TestSpecification> tests;
    const double confinements[] = {0, 10e6, 20.68e6, 35e6};
    for (unsigned int t = 0; t < 4; ++t)
      {
        discrepancy::TestSpecification spec;
        spec.id          = "T" + std::to_string(t);
        spec.confinement = confinements[t];
        spec.strain_rate = c.two_rates && t % 2 ? 1e-3 : 1e-5;
        tests.push_back(spec);
      }
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      discrepancy::write_tests("tests_" + c.name + ".csv", tests);
    MPI_Barrier(MPI_COMM_WORLD);
    const std::string synthetic =
      "set Simulation type = synthetic data\n" + material + c.truth_override +
      "subsection Synthetic data\n  set Tests file = tests_" + c.name +
      ".csv\n  set Hidden effects = " + c.hidden +
      "\n  set Maximum axial strain = 0.03\n  set Seed = 5\n"
      "  set Volumetric strain noise = " +
      std::to_string(c.volumetric_noise) +
      "\nend\nsubsection Output\n  set Output directory = synthetic_" + c.name +
      "\n  set Existing directory = overwrite\nend\n";
    discrepancy::run_synthetic_data_mode(
      read_run_parameters_from_string(synthetic), MPI_COMM_WORLD);
    const std::string fit =
      "set Simulation type = discrepancy\n" + material +
      "subsection Discrepancy\n  set Tests file = synthetic_" + c.name +
      "/tests.csv\n  set Observations file = synthetic_" + c.name +
      "/observations.csv\n  set Base parameters = initial strength\nend\n"
      "subsection Output\n  set Output directory = discrepancy_" +
      c.name +
      "\n  set Existing directory = overwrite\n"
      "  set Screen output = test\nend\n";
    return discrepancy::run_discrepancy_mode(
      read_run_parameters_from_string(fit), MPI_COMM_WORLD);
  }

  /** The fitted value (report unit) and error of the effect @p effect. */
  std::pair<double, double>
  fitted_effect(const discrepancy::WorkflowResult &result,
                const std::string                 &effect)
  {
    // the parameters are not at hand here: the report unit factors of the
    // library's one-parameter effects
    const std::map<std::string, double> factor = {
      {"post-peak softening", 1},
      {"pressure-dependent strength", 180 / M_PI},
      {"strain hardening", 1e-9},
      {"rate dependence", 1}};
    const auto &fit = result.final_fit;
    // effect parameters follow the one base parameter in library order
    const auto         names = discrepancy::EffectRegistry::names();
    const unsigned int index =
      1 + (std::find(names.begin(), names.end(), effect) - names.begin());
    for (unsigned int c = 0; c < fit.fitted.size(); ++c)
      if (fit.fitted[c] == index)
        return {fit.values[index] * factor.at(effect),
                fit.errors[c] * factor.at(effect)};
    return {std::nan(""), std::nan("")};
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log                       log;

  {
    const auto result = run_case({"none", "", {}});
    log.check("nothing hidden: no effect named", result.named_effects.empty());
    log.check("nothing hidden: consistent with noise",
              result.consistent_with_noise);
    bool rate_not_testable = false;
    for (const auto &s : result.rounds.front().scores)
      if (s.effect == "rate dependence")
        rate_not_testable = s.status == "NOT TESTABLE";
    log.check("one strain rate: rate dependence NOT TESTABLE",
              rate_not_testable);
  }

  const std::vector<Case> singles = {
    {"softening", "post-peak softening : 0.5", {{"post-peak softening", 0.5}}},
    {"pressure",
     "pressure-dependent strength : 8",
     {{"pressure-dependent strength", 8}}},
    {"hardening", "strain hardening : 4", {{"strain hardening", 4}}},
    {"rate", "rate dependence : 0.04", {{"rate dependence", 0.04}}, true}};
  for (const Case &c : singles)
    {
      const auto        result = run_case(c);
      const std::string effect = c.expected.front().first;
      const std::string tag    = "hidden " + effect;
      log.check(tag + ": named first",
                !result.rounds.empty() &&
                  result.rounds.front().chosen == effect);
      log.check(tag + ": final set is exactly it",
                result.named_effects == std::vector<std::string>{effect});
      const auto [value, error] = fitted_effect(result, effect);
      log.check_below(tag + ": recovered within 3 standard errors",
                      std::abs(value - c.expected.front().second) / error,
                      3);
      log.check(tag + ": consistent with noise after",
                result.consistent_with_noise);
    }

  {
    // The same case again: its runs come from the cache, with the same fit.
    const auto        first = run_case(singles.front());
    const auto        again = run_case(singles.front());
    const std::string json =
      rockcut_tests::read_file("discrepancy_softening/discrepancy.json");
    log.check("rerun: every forward run from the cache",
              json.find("\"forward_runs\": 0,") != std::string::npos &&
                json.find("\"cache_hits\": 0,") == std::string::npos);
    log.check("rerun: the same fit",
              first.final_fit.chi2 == again.final_fit.chi2);
  }

  {
    const auto result =
      run_case({"pair",
                "post-peak softening : 0.5, pressure-dependent strength : 8",
                {}});
    std::vector<std::string> named = result.named_effects;
    std::sort(named.begin(), named.end());
    log.check("pair: both named",
              named == std::vector<std::string>{"post-peak softening",
                                                "pressure-dependent strength"});
  }

  {
    // A pair in which one effect needs the other first.
    const auto result = run_case(
      {"chain",
       "post-peak softening : 0.5, confinement-dependent ductility : 100",
       {}});
    log.check("softening then ductility: both named, in that order",
              result.named_effects ==
                std::vector<std::string>{"post-peak softening",
                                         "confinement-dependent ductility"});
    bool no_tension = false;
    for (const auto &s : result.rounds.back().scores)
      if (s.effect == "tension cut-off")
        no_tension = s.status == "NOT TESTABLE";
    log.check("triaxial compression: tension cut-off NOT TESTABLE", no_tension);
  }

  {
    const auto result = run_case(
      {"decoy",
       "",
       {},
       false,
       "subsection Material\n  subsection Elasticity\n    set Poisson's "
       "ratio = 0.35\n  end\nend\n",
       2e-5});
    log.check("decoy: UNEXPLAINED",
              result.verdict.rfind("UNEXPLAINED", 0) == 0);
    log.check("decoy: no confident wrong name", result.named_effects.empty());
  }
  return log.exit_code();
}
