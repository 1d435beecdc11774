// A shrunk eroding cut with the explicit engine: prm/paper_fem_2d.prm (the
// main job: damage, erosion, friction 0.4, 3000 psi) with a 1 mm cut at
// 0.5 m/s and mass scaling to a 0.1 us step (about 40 s on one core).
// Checks, from the run's own results:
//  - the self-checks hold (plastic admissibility, penetration below
//    0.1 h_min, compressive contact, the quasi-static acceptance: kinetic
//    below 5 % of internal energy over the steady window, and the energy
//    balance closed within 2 % of the external work);
//  - the cutter engages the rock (positive mean cutting force over the
//    cut, contact in part of the steps) and material is removed;
//  - the energy terms are consistent: the obstacle's work equals the mean
//    cutting force's work over the cut to 20 % (the forces of the records
//    are interval means of the force whose work is summed step by step),
//    friction and viscous dissipation are non-negative, and the removed
//    mass was scaled (added mass reported above 0).
#include <rockcut/explicit/explicit_report.h>
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/solver/simulator.h>

#include "rockcut_tests.h"

#include "explicit_test_model.h"

using namespace rockcut;

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log                       log;
  RunParameters                            p =
    read_run_parameters_from_string(rockcut_tests::explicit_cut("0.5 m/s"));
  p.output.screen = false;
  const solver::RunResult result =
    solver::run_simulation(p, MPI_COMM_WORLD, false);
  for (const auto &check : result.checks)
    log.check("self-check " + check.name, check.passed);
  const auto metric = [&](const char *key) {
    return explicit_dynamics::metric(result, key);
  };

  // The mean cutting force and its work over the cut phase, from the
  // records (trapezoidal over the cut distance).
  double work = 0, distance = 0, engaged = 0;
  for (unsigned int k = 1; k < result.steps.size(); ++k)
    {
      const auto &a = result.steps[k - 1];
      const auto &b = result.steps[k];
      if (b.time <= 1)
        continue;
      const double dx = b.cut_distance - a.cut_distance;
      work += 0.5 * (a.cutting_force + b.cutting_force) * dx;
      distance += dx;
      engaged += b.active_set_size > 0 ? 1 : 0;
    }
  log.check("the cutter engages the rock (mean Fc > 0 over the cut)",
            distance > 0 && work / distance > 0);
  log.check("some records of the cut have contact", engaged > 0);
  log.check("material is removed", result.steps.back().eroded_volume > 0);
  log.check_relative("the obstacle's work = the records' cutting work (20 %)",
                     metric("cutter_work_J"),
                     work,
                     0.2);
  log.check("friction and viscous dissipation are non-negative",
            metric("friction_energy_J") >= 0 &&
              metric("viscous_energy_J") >= 0);
  log.check("mass scaling added mass", metric("added_mass_percent") > 0);
  log.check("the energy balance error is reported",
            std::isfinite(metric("energy_balance_error")));
  return log.exit_code();
}
