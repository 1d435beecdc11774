// The cutter's corner against a face between two nodes: a sharp PDC cutter
// (20 deg back-rake, edge radius 20 um) pressed 15 um into a 4 x 2 mm
// plane-strain elastic block (E 50 GPa, 0.125 mm cells at the surface),
// then moved 20 um along it, explicit at 1 m/s with a fixed 0.01 us step.
// The depth is below (h/2) tan(20 deg), so with the corner midway between
// two surface nodes neither node reaches the cutter's faces. Checks:
//  - without 'Corner contact' no node touches the cutter (contact in no
//    step, no force) and the corner's apex goes into the rock by the
//    prescribed depth less its height above the rounded tip's lowest point,
//    r (1 - cos(45 deg - back-rake)) (closed form, 1 %);
//  - with it the normal force between nodes agrees with the one on a node
//    (the cutter moved by h/2) within 10 %, so where the corner meets the
//    mesh no longer decides whether it carries load; the corner's depth
//    below the face stays under 5 % of the cell size, and the energy
//    balance closes within 0.1 % of the cutter work.
#include <rockcut/explicit/explicit_report.h>
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/solver/simulator.h>

#include <cmath>

#include "explicit_test_model.h"

using namespace rockcut;

namespace
{
  constexpr double depth       = 15e-6;
  constexpr double edge_radius = 20e-6;
  constexpr double back_rake   = 20 * M_PI / 180;
  constexpr double cell_size   = 0.125e-3;

  /** The run with the corner at @p position (mm) and @p corner_contact. */
  solver::RunResult
  run(const std::string &position, const bool corner_contact)
  {
    const std::string extra =
      "subsection Cutter\n set Initial position = " + position +
      " mm\nend\nsubsection Solver\n subsection Explicit\n"
      "  set Corner contact = " +
      (corner_contact ? "true" : "false") + "\n end\nend\n";
    RunParameters p = read_run_parameters_from_string(
      rockcut_tests::sharp_corner_on_elastic_block(extra));
    p.output.screen = false;
    return solver::run_simulation(p, MPI_COMM_WORLD, false);
  }

  /** The largest normal force of @p result's records, N. */
  double
  peak_normal_force(const solver::RunResult &result)
  {
    double f = 0;
    for (const auto &s : result.steps)
      f = std::max(f, std::abs(s.normal_force));
    return f;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log                       log;
  const auto metric = [](const solver::RunResult &r, const char *key) {
    return explicit_dynamics::metric(r, key);
  };

  // Between the surface nodes at 1 and 1.125 mm, and on the node at 1 mm.
  const solver::RunResult free_corner = run("1.0625", false);
  const double            apex_depth =
    depth - edge_radius * (1 - std::cos(M_PI / 4 - back_rake));
  log.check("without corner contact no node touches the cutter",
            metric(free_corner, "contact_duty") == 0 &&
              peak_normal_force(free_corner) == 0);
  log.check_relative("without it the corner goes in by the depth less the "
                     "apex height (1 %)",
                     metric(free_corner, "corner_depth_max_m"),
                     apex_depth,
                     0.01);

  const solver::RunResult between = run("1.0625", true);
  const solver::RunResult on_node = run("1.0", true);
  log.line("normal force between nodes " +
           rockcut_tests::rounded(peak_normal_force(between)) +
           " N, on a node " +
           rockcut_tests::rounded(peak_normal_force(on_node)) + " N");
  log.check_relative("with it the force between nodes = on a node (10 %)",
                     peak_normal_force(between),
                     peak_normal_force(on_node),
                     0.1);
  log.check_below("the corner stays within 5 % of a cell of the face",
                  metric(between, "corner_depth_max_m") / cell_size,
                  0.05);
  log.check("no corner passes a face unseen",
            metric(between, "buried_corner_steps") == 0);
  log.check_below("energy balance closes (0.1 %)",
                  metric(between, "energy_balance_error"),
                  1e-3);
  return log.exit_code();
}
