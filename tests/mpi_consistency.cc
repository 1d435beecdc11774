// The implicit engine on 2 ranks against 1: the smoke cases
// prm/smoke_2d.prm and prm/smoke_3d.prm run quasi-statically on a law that
// Newton carries (the shipped hardening on a Drucker-Prager cone, without
// softening or damage) give the same forces at every step on 2 ranks as on
// 1, within 1e-6 relative. The explicit engine's cases (with softening,
// damage and erosion) are tests/explicit_mpi_consistency. The test runs
// each case on MPI_COMM_WORLD (2 ranks) and then on a communicator holding
// rank 0 alone.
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
  const std::string                        implicit =
    "subsection Solver\n set Time integration = quasi-static\nend\n" +
    rockcut_tests::smooth_rock() +
    "subsection Output\n set Visualization format = none\nend\n";
  compare(log, "smoke_2d", implicit);
  compare(log, "smoke_3d", implicit);
  return log.exit_code();
}
