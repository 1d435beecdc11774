// The score test on a linear Gaussian model, where it is exact: for
// y = A theta + b p + noise, the score statistic z^2 of the candidate p at
// the base fit equals the likelihood-ratio statistic chi2(base) -
// chi2(base + p) to 1e-10 (both are the same quadratic form). The test also
// checks the workflow's labels on the same model: a candidate with zero
// sensitivity is NOT TESTABLE, one lying in the span of A is ALIASED with
// the base parameter it copies, the hidden one is named and recovered
// within 3 standard errors, and the final chi2/nu is within the noise band;
// with nothing hidden nothing is named.
#include <rockcut/discrepancy/workflow.h>

#include <random>

#include "rockcut_tests.h"

using namespace rockcut::discrepancy;

namespace
{
  /** y = theta_0 + theta_1 x + p_hidden x^2 + p_null 0 + p_alias x. */
  class LinearModel : public ParametricModel
  {
  public:
    LinearModel(const double hidden, const unsigned int seed)
    {
      auto base = [](const std::string &name) {
        ModelParameter p;
        p.name  = name;
        p.start = 0.5;
        p.lower = -100;
        p.upper = 100;
        p.step  = 0.1;
        return p;
      };
      auto effect = [](const std::string &name) {
        ModelParameter p;
        p.name   = name;
        p.effect = name;
        p.lower  = 0;
        p.upper  = 100;
        p.step   = 0.1;
        return p;
      };
      list = {base("offset"),
              base("slope"),
              effect("curvature"),
              effect("inert"),
              effect("copy of slope")};
      std::mt19937                     random(seed);
      std::normal_distribution<double> noise(0.0, 1.0);
      for (unsigned int i = 0; i < 40; ++i)
        {
          ObservationInfo o;
          o.x     = i / 39.0;
          o.sigma = 0.05 + 0.01 * (i % 3);
          o.value = 1 + 2 * o.x + hidden * o.x * o.x + o.sigma * noise(random);
          o.test_id = "line";
          o.channel = "y";
          o.block   = i < 20 ? "pre-peak" : "post-peak";
          data.push_back(o);
        }
    }

    const std::vector<ModelParameter> &
    parameters() const override
    {
      return list;
    }

    const std::vector<ObservationInfo> &
    observations() const override
    {
      return data;
    }

    std::vector<std::vector<double>>
    predict(const std::vector<std::vector<double>> &sets) const override
    {
      std::vector<std::vector<double>> result;
      for (const auto &p : sets)
        {
          std::vector<double> y;
          for (const auto &o : data)
            y.push_back(p[0] + p[1] * o.x + p[2] * o.x * o.x + 0 * p[3] +
                        p[4] * o.x);
          result.push_back(y);
        }
      return result;
    }

  private:
    std::vector<ModelParameter>  list;
    std::vector<ObservationInfo> data;
  };
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log                       log;
  WorkflowOptions                          options;
  options.fit_tolerance = 1e-16;

  // z^2 = LR for a linear model, with and without a hidden curvature.
  for (const double hidden : {0.3, 1.0})
    {
      const LinearModel model(hidden, 7);
      const FitResult   base =
        fit(model, {0.5, 0.5, 0, 0, 0}, {0, 1}, 100, 1e-16);
      const auto columns = weighted_sensitivities(
        model, base.values, {2}, model.predict({base.values})[0]);
      const ScoreResult score =
        score_test(base.residual, base.jacobian, columns[0]);
      // The unconstrained refit: start the curvature inside its bounds.
      std::vector<double> start = base.values;
      start[2]                  = 0.1;
      ModelParameter    wide    = model.parameters()[2];
      const FitResult   with    = fit(model, start, {0, 1, 2}, 100, 1e-16);
      const double      lr      = base.chi2 - with.chi2;
      const std::string tag =
        "hidden curvature " + rockcut_tests::rounded(hidden);
      log.check(tag + ": the refit is interior", with.values[2] > 0);
      log.check_relative(tag + ": z^2 = chi2 drop",
                         score.z * score.z,
                         lr,
                         1e-10);
    }

  // The workflow's labels on the hidden-curvature model.
  const LinearModel                  model(0.3, 11);
  const WorkflowResult               result = run_workflow(model, options);
  std::map<std::string, std::string> status;
  for (const auto &s : result.rounds.front().scores)
    status[s.effect] = s.status;
  log.check("inert candidate is NOT TESTABLE",
            status["inert"] == "NOT TESTABLE");
  log.check("copy of a base parameter is ALIASED",
            status["copy of slope"] == "ALIASED");
  bool aliases_slope = false;
  for (const auto &s : result.rounds.front().scores)
    for (const auto &name : s.aliases)
      aliases_slope = aliases_slope || name == "slope";
  log.check("ALIASED names the slope", aliases_slope);
  log.check("the curvature is named, alone",
            result.named_effects == std::vector<std::string>{"curvature"});
  const auto  &fitted = result.final_fit.fitted;
  const double error =
    result.final_fit
      .errors[std::find(fitted.begin(), fitted.end(), 2u) - fitted.begin()];
  log.check_below("curvature recovered within 3 standard errors",
                  std::abs(result.final_fit.values[2] - 0.3) / error,
                  3);
  log.check("final misfit within the noise band", result.consistent_with_noise);

  // 'Refit starts = best' fits from the start of least misfit only: on a
  // linear model (one minimum) it names the same effect and reaches the
  // same fit as fitting from every start.
  WorkflowOptions screened     = options;
  screened.screen_refit_starts = true;
  const WorkflowResult best    = run_workflow(model, screened);
  log.check("best start only: the curvature is named, alone",
            best.named_effects == std::vector<std::string>{"curvature"});
  log.check_below(
    "best start only: the same curvature as from every start",
    std::abs(best.final_fit.values[2] - result.final_fit.values[2]) / error,
    1e-3);

  // Negative control: nothing hidden, nothing named.
  const WorkflowResult null = run_workflow(LinearModel(0, 11), options);
  log.check("nothing hidden: no effect named", null.named_effects.empty());
  log.check("nothing hidden: consistent with noise",
            null.consistent_with_noise &&
              null.verdict == "consistent with noise");
  return log.exit_code();
}
