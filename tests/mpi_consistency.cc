// The smoke cases prm/smoke_2d.prm and prm/smoke_3d.prm, and a short cut of
// prm/paper_fem_2d.prm with damage, erosion and friction, give the same
// forces on 2 ranks as on 1: the relative difference at every step stays
// below 1e-6 for the smoke cases and below 10 times the Newton tolerance
// (1e-4) for the eroding cut, whose softening amplifies round-off up to the
// tolerance its solves are converged to (it measured 7e-6 with the fixed
// tension length). The cut must also erode the same volume at every step
// (relative 1e-9): the erosion decisions do not depend on the partition.
// The test runs each case on MPI_COMM_WORLD (2 ranks) and then on a
// communicator holding rank 0 alone.
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/solver/simulator.h>

#include <sstream>

#include "rockcut_tests.h"

using namespace rockcut;

namespace
{
  double
  largest_difference(const solver::RunResult &a, const solver::RunResult &b)
  {
    double scale = 0, difference = 0;
    for (unsigned int k = 0; k < a.steps.size(); ++k)
      {
        const auto &x = a.steps[k];
        const auto &y = b.steps[k];
        scale         = std::max(
          {scale, std::abs(x.cutting_force), std::abs(x.normal_force)});
        difference = std::max({difference,
                               std::abs(x.cutting_force - y.cutting_force),
                               std::abs(x.normal_force - y.normal_force),
                               std::abs(x.lateral_force - y.lateral_force)});
      }
    return difference / scale;
  }

  /** Largest difference of the eroded volume over the steps, relative. */
  double
  largest_volume_difference(const solver::RunResult &a,
                            const solver::RunResult &b)
  {
    double scale = 0, difference = 0;
    for (unsigned int k = 0; k < a.steps.size(); ++k)
      {
        scale      = std::max(scale, std::abs(a.steps[k].eroded_volume));
        difference = std::max(difference,
                              std::abs(a.steps[k].eroded_volume -
                                       b.steps[k].eroded_volume));
      }
    return scale > 0 ? difference / scale : difference;
  }

  /**
   * Run @p name (with @p overrides) on 2 ranks and on 1 and check that the
   * forces agree to @p force_bound relative (and, if the cut erodes, the
   * eroded volumes to 1e-9).
   */
  void
  compare(rockcut_tests::Log &log,
          const std::string  &name,
          const std::string  &overrides   = "",
          const double        force_bound = 1e-6)
  {
    const RunParameters parameters = read_run_parameters_from_string(
      "include " SOURCE_DIR "/../prm/" + name + ".prm\n" + overrides);
    const solver::RunResult parallel =
      solver::run_simulation(parameters, MPI_COMM_WORLD, false);

    const unsigned int rank =
      dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
    MPI_Comm alone;
    MPI_Comm_split(MPI_COMM_WORLD, rank == 0 ? 0 : MPI_UNDEFINED, 0, &alone);
    if (rank == 0)
      {
        const solver::RunResult serial =
          solver::run_simulation(parameters, alone, false);
        MPI_Comm_free(&alone);
        log.check(name + ": same number of steps on 1 and 2 ranks",
                  serial.steps.size() == parallel.steps.size());
        log.check(name + ": same number of dofs",
                  serial.n_dofs == parallel.n_dofs);
        if (serial.steps.size() == parallel.steps.size())
          {
            std::ostringstream bound;
            bound << force_bound;
            log.check_below(name +
                              ": forces on 2 ranks = forces on 1 rank (rel. " +
                              bound.str() + ")",
                            largest_difference(serial, parallel),
                            force_bound);
            if (!serial.steps.empty() && serial.steps.back().eroded_volume > 0)
              log.check_below(name + ": same eroded volume at every step "
                                     "(rel. 1e-9)",
                              largest_volume_difference(serial, parallel),
                              1e-9);
          }
      }
    MPI_Barrier(MPI_COMM_WORLD);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log                       log;
  compare(log, "smoke_2d");
  compare(log, "smoke_3d");
  // A short cut with damage, erosion and friction: the erosion decisions
  // and hence the forces must not depend on the partition.
  compare(log,
          "paper_fem_2d",
          "subsection Cutter\n set Cut length = 1.4 mm\nend\n"
          "subsection Loading\n set Cut steps = 28\nend\n"
          "subsection Output\n set Visualization format = none\nend\n",
          1e-4);
  return log.exit_code();
}
