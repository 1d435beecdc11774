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
#include "rockcut_mpi_comparison.h"

using namespace rockcut;

namespace
{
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
    rockcut_tests::compare_on_ranks(log,
                                    name,
                                    read_run_parameters_from_string(
                                      "include " SOURCE_DIR "/../prm/" + name +
                                      ".prm\n" + overrides),
                                    force_bound);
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
