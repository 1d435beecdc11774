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
//  - Under a confining pressure p (the block's free faces and the contact
//    face carry p, the geostatic stress -p I): with 'Contact/Friction on
//    total normal stress' the friction acts on the total normal stress, so
//    in slip Fc = mu (Fn + p A) to 1e-6 (Fn the excess over p, A = l w the
//    contact face, all of whose nodes are active); without it Fc/Fn = mu
//    as before. Both linearisations, which give the same Fn (the friction
//    the equations carry moves Fn by 0.3 %).
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/solver/simulator.h>

#include "rockcut_tests.h"

using namespace rockcut;

namespace
{
  /** Length and width of the block, and its cell size, in m. */
  const double block_length = 2e-3, block_width = 1e-3, cell = 0.125e-3;

  solver::RunResult
  drag(const double       mu,
       const double       slide_um,
       const unsigned int steps,
       const std::string &linearisation = "fixed point",
       const double       pressure_MPa  = 0,
       const bool         total_normal  = false)
  {
    const std::string text = R"(
set Dimension = 2
subsection Rock sample
  set Length = )" + std::to_string(block_length * 1e3) +
                             R"( mm
  set Height = 1 mm
  set Width = )" + std::to_string(block_width * 1e3) +
                             R"( mm
  set Coarse cell size = )" + std::to_string(cell * 1e3) +
                             R"( mm
end
subsection Mesh refinement
  set Groove refinement levels = 0
  set Contact refinement levels = 0
end
subsection Boundary conditions
  set Confining pressure = )" +
                             std::to_string(pressure_MPa) +
                             R"( MPa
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
  set Friction on total normal stress = )" +
                             (total_normal ? "true" : "false") + R"(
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

  const double       p_MPa = 10, p_confining = p_MPa * 1e6;
  const unsigned int top_nodes =
    static_cast<unsigned int>(std::round(block_length / cell)) + 1;
  double fixed_point_fn = 0; // Fn of the fixed point, total normal stress
  for (const std::string linearisation : {"fixed point", "consistent"})
    {
      const double mu = 0.3;
      const auto on = drag(mu, 20, 4, linearisation, p_MPa, true).steps.back();
      const auto off =
        drag(mu, 20, 4, linearisation, p_MPa, false).steps.back();
      const std::string tag = "slip under p (" + linearisation + ")";
      log.check(tag + ": every node of the top face is active",
                on.active_set_size == top_nodes &&
                  off.active_set_size == top_nodes);
      log.check(tag + ": no node sticks",
                on.stick_nodes == 0 && off.stick_nodes == 0);
      log.check_relative(tag + ", total normal stress: Fc = mu (Fn + p A)",
                         on.cutting_force,
                         mu * (on.normal_force +
                               p_confining * block_length * block_width),
                         1e-6);
      // The friction the equations carry decides Fn: the consistent rows
      // must carry the same mu (lambda + p) A as the fixed-point loads.
      if (linearisation == "fixed point")
        fixed_point_fn = on.normal_force;
      else
        log.check_relative(tag + ", total normal stress: Fn as with the "
                                 "fixed point",
                           on.normal_force,
                           fixed_point_fn,
                           1e-6);
      log.check_relative(tag + ", contact pressure: Fc/Fn = mu",
                         off.cutting_force / off.normal_force,
                         mu,
                         1e-6);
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
