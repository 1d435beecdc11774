// Coulomb friction in the active set: an elastic block, fixed at its base,
// is pressed by a rigid flat punch wider than the block and then dragged
// sideways.
//  - Slip: a drag far beyond the elastic shear capacity makes every contact
//    node slip, and the tangential over normal force equals mu (0.3 and
//    0.6) to 1e-6.
//  - Stick: a drag far below it keeps the nodes stuck: the tangential force
//    stays below mu Fn, nearly every active node is stuck, and the force
//    doubles when the drag doubles (elastic shear, no slip).
//  - mu = 0 gives no tangential force.
//  - The slip tests pass with both friction linearisations (fixed-point
//    loads and consistent rows), and the two give the same forces.
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/solver/simulator.h>

#include "rockcut_tests.h"

using namespace rockcut;

namespace
{
  solver::RunResult
  drag(const double       mu,
       const double       slide_um,
       const unsigned int steps,
       const std::string &linearisation = "fixed point")
  {
    const std::string text = R"(
set Dimension = 2
subsection Rock sample
  set Length = 2 mm
  set Height = 1 mm
  set Width = 1 mm
  set Coarse cell size = 0.125 mm
end
subsection Mesh refinement
  set Groove refinement levels = 0
  set Contact refinement levels = 0
end
subsection Boundary conditions
  set Confining pressure = 0
end
subsection Obstacle
  set Type = flat punch
  set Punch half width = 2 mm
  set Punch height = 1 mm
  set Position x = 1 mm
  set Indentation depth = 0.001 mm
  set Slide distance = )" + std::to_string(slide_um * 1e-3) +
                             R"( mm
end
subsection Contact
  set Release iterations = 10
  set Friction coefficient = )" +
                             std::to_string(mu) +
                             R"(
  set Search margin = 0.5 mm
  set Friction linearisation = )" +
                             linearisation + R"(
end
)" + rockcut_tests::elastic_rock() +
                             R"(
subsection Loading
  set Indentation steps = 2
  set Cut steps = )" + std::to_string(steps) +
                             R"(
end
subsection Solver
  set Linear solver = direct
  set Maximum Newton iterations = 100
end
subsection Output
  set Visualization format = none
end
)";
    return solver::run_simulation(read_run_parameters_from_string(text),
                                  MPI_COMM_WORLD,
                                  false);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log                       log;
  for (const std::string linearisation : {"fixed point", "consistent"})
    for (const double mu : {0.3, 0.6})
      {
        const auto        run  = drag(mu, 20, 4, linearisation);
        const auto       &last = run.steps.back();
        const std::string tag =
          "slip, mu " + rockcut_tests::rounded(mu) + " (" + linearisation + ")";
        log.check_relative(tag + ": Fc/Fn = mu",
                           last.cutting_force / last.normal_force,
                           mu,
                           1e-6);
        log.check(tag + ": no node sticks", last.stick_nodes == 0);
        if (linearisation == "consistent")
          {
            const auto fixed_point = drag(mu, 20, 4).steps.back();
            log.check_relative(tag + ": Fn as with the fixed point",
                               last.normal_force,
                               fixed_point.normal_force,
                               1e-6);
          }
      }

  const auto small       = drag(0.6, 0.02, 1).steps.back();
  const auto double_drag = drag(0.6, 0.04, 1).steps.back();
  log.check_below("stick: Fc/Fn below mu",
                  small.cutting_force / small.normal_force,
                  0.6);
  log.check("stick: Fc > 0", small.cutting_force > 0);
  log.check_below("stick: at least 90 % of the active nodes stick",
                  1 - double(small.stick_nodes) / small.active_set_size,
                  0.1);
  log.check_relative("stick: twice the drag, twice the tangential force",
                     double_drag.cutting_force / small.cutting_force,
                     2,
                     0.02);

  const auto frictionless = drag(0, 20, 2).steps.back();
  log.check_below("mu = 0: no tangential force",
                  std::abs(frictionless.cutting_force),
                  1e-8 * frictionless.normal_force);
  return log.exit_code();
}
