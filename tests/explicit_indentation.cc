// Explicit against quasi-static on a slow indentation without erosion: a
// rigid cylinder (2D 'sphere', R = 1 mm) pressed 0.1 mm into a 4 x 2 mm
// plane-strain block of Carthage limestone (Drucker-Prager with the shipped
// hardening table, no softening or damage, no erosion), sides on rollers. The
// quasi-static run (10 Newton load steps, exact contact by the active set) is
// the reference; the explicit run moves the cylinder at 2 m/s (0.04 % of the
// P-wave speed, over about 30 periods of the block's lowest mode) with penalty
// contact (stiffness factor 2). Checks:
//  - the contact force at depths 0.05, 0.08 and 0.1 mm agrees with the
//    quasi-static one within 5 % (measured 3.6, 1.7 and 2.0 %: the penalty
//    lets the rock surface lag the cylinder by its penetration, 1.5 to
//    3 um here, which is the main difference);
//  - the largest penetration stays below 5 % of the depth;
//  - the run is quasi-static (kinetic energy below 1e-3 of the internal
//    energy at the end) and its energy balance closes within 0.1 %.
#include <rockcut/explicit/explicit_report.h>
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/solver/simulator.h>

#include "rockcut_tests.h"

#include "explicit_test_model.h"

using namespace rockcut;

namespace
{
  /** The normal force of @p result's records at depth @p depth (linear). */
  double
  force_at(const solver::RunResult &result, const double depth)
  {
    const auto &s = result.steps;
    for (unsigned int k = 1; k < s.size(); ++k)
      if (s[k].depth >= depth - 1e-15)
        {
          const double f =
            (depth - s[k - 1].depth) / (s[k].depth - s[k - 1].depth);
          return (1 - f) * s[k - 1].normal_force + f * s[k].normal_force;
        }
    return s.back().normal_force;
  }

  /** Run the indentation with @p integration. */
  solver::RunResult
  run(const std::string &integration)
  {
    RunParameters p =
      read_run_parameters_from_string(rockcut_tests::explicit_indentation(
        "0.1 mm",
        "subsection Solver\n set Time integration = " + integration +
          "\nend\n"));
    p.output.screen = false;
    return solver::run_simulation(p, MPI_COMM_WORLD, false);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log                       log;
  const solver::RunResult                  quasi_static = run("quasi-static");
  const solver::RunResult                  dynamic      = run("explicit");
  for (const double depth : {0.05e-3, 0.08e-3, 0.1e-3})
    {
      const double      reference      = force_at(quasi_static, depth);
      const double      explicit_force = force_at(dynamic, depth);
      const std::string at = rockcut_tests::rounded(depth * 1e3) + " mm";
      log.line("depth " + at + ": Fn quasi-static " +
               rockcut_tests::rounded(reference) + " N, explicit " +
               rockcut_tests::rounded(explicit_force) + " N");
      log.check_relative("contact force at " + at + " = quasi-static (5 %)",
                         explicit_force,
                         reference,
                         0.05);
    }
  double penetration = 0;
  for (const auto &s : dynamic.steps)
    penetration = std::max(penetration, s.max_penetration);
  log.check_below("penetration below 5 % of the depth",
                  penetration / 0.1e-3,
                  0.05);
  const double kinetic = explicit_dynamics::metric(dynamic, "kinetic_energy_J");
  const double internal =
    explicit_dynamics::metric(dynamic, "internal_energy_J");
  log.check_below("at rest at the end (kinetic / internal energy)",
                  kinetic / internal,
                  1e-3);
  log.check_below("energy balance closes (0.1 %)",
                  explicit_dynamics::metric(dynamic, "energy_balance_error"),
                  1e-3);
  return log.exit_code();
}
