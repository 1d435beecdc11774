// 'Erosion/Release ramp steps' in a real cut: the shrunk cut of
// prm/paper_fem_2d.prm (the test paper_fem_2d's), whose solve after one
// removal fails, run without the ramp and with 16 ramp sub-steps.
//  - Both runs converge and pass their self-checks.
//  - Without the ramp at least one step records a removal left
//    unequilibrated (StepRecord::removal_unequilibrated).
//  - They differ: the ramp converged at least one sub-step and changed the
//    state after that removal (if none converged, the state would be
//    restored and the runs would be the same to the last digit).
//  - They are identical (forces and relaxed forces to 1e-9) over the first
//    steps: the ramp does not act before a solve after a removal fails.
// (After the failed removal the next load step may still reach the same
// equilibrium in both runs; the paths part where the history differs.)
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/postprocess/results.h>
#include <rockcut/solver/simulator.h>

#include <cmath>

#include "rockcut_tests.h"

using namespace rockcut;

namespace
{
  /** The shrunk cut with @p ramp_steps release sub-steps. */
  solver::RunResult
  cut(const unsigned int ramp_steps)
  {
    const RunParameters parameters = read_run_parameters_from_string(
      "include " SOURCE_DIR "/../prm/paper_fem_2d.prm\n"
      "subsection Cutter\n set Cut length = 1.5 mm\nend\n"
      "subsection Loading\n set Cut steps = 30\nend\n"
      "subsection Erosion\n set Release ramp steps = " +
      std::to_string(ramp_steps) +
      "\nend\n"
      "subsection Output\n set Visualization format = none\nend\n");
    return solver::run_simulation(parameters, MPI_COMM_WORLD, false);
  }

  /** Whether two forces agree to 1e-9 of @p scale. */
  bool
  same(const double a, const double b, const double scale)
  {
    return std::abs(a - b) <= 1e-9 * scale;
  }

  /** Whether every self-check of @p result passed. */
  bool
  all_checks_pass(const solver::RunResult &result)
  {
    for (const auto &check : result.checks)
      if (!check.passed)
        return false;
    return !result.checks.empty();
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log                       log;
  const solver::RunResult                  plain  = cut(0);
  const solver::RunResult                  ramped = cut(16);
  log.check("without the ramp: every self-check passes",
            all_checks_pass(plain));
  log.check("with 16 ramp sub-steps: every self-check passes",
            all_checks_pass(ramped));

  // The premise: without the ramp a solve after a removal fails, and the
  // record says so.
  log.check("without the ramp: a removal is left to the next load step",
            postprocess::count_unequilibrated_removals(plain.steps) > 0);
  double scale = 0;
  for (const auto &step : plain.steps)
    scale = std::max(scale, std::abs(step.cutting_force));
  const unsigned int n     = std::min(plain.steps.size(), ramped.steps.size());
  unsigned int       first = n;
  for (unsigned int k = 0; k < n && first == n; ++k)
    {
      const auto &a = plain.steps[k];
      const auto &b = ramped.steps[k];
      if (!same(a.cutting_force, b.cutting_force, scale) ||
          !same(a.normal_force, b.normal_force, scale) ||
          !same(a.cutting_force_relaxed, b.cutting_force_relaxed, scale) ||
          !same(a.normal_force_relaxed, b.normal_force_relaxed, scale))
        first = k;
    }
  log.check("the ramp changes the cut (at least one sub-step converged)",
            first < n || plain.steps.size() != ramped.steps.size());
  log.check("identical steps before the first difference", first > 0);
  return log.exit_code();
}
