// Selective mass scaling with its target as a multiple f of the mesh's
// stable step ('Target time step factor'), against a fixed target step,
// on uniform blocks of 8 x 8 and 16 x 16 square Q1 cells of elastic rock
// (cell sizes h and h/2; vertical displacements held, so that every cell
// has the same limit). Checks, each against the closed form:
//  - the engine's time step is f times its unscaled step (safety factor
//    times the smallest cell limit) on both meshes (1e-9);
//  - every cell's density is raised by f^2 on both meshes: the largest
//    factor is f^2 and the added mass 100 (f^2 - 1) % (1e-9), so the
//    refined mesh carries the same added density;
//  - with the coarse mesh's target as a fixed step the fine mesh's factor
//    is (2 f)^2 (1e-9): a fixed target adds four times the density per
//    level of refinement;
//  - summary's target (MassScalingReport::target_time_step) is the step.
#include <deal.II/base/mpi.h>

#include <cmath>

#include "rockcut_tests.h"

#include "explicit_test_model.h"

using namespace rockcut;
using namespace dealii;

namespace
{
  const double f = 4;

  /** What the engine chose on an n x n block of 4 mm. */
  struct Scaling
  {
    double step = 0, unscaled_step = 0, largest_factor = 0, added_percent = 0,
           reported_target = 0;
  };

  Scaling
  scaling(const unsigned int n, const double factor, const double target)
  {
    RunParameters           p   = rockcut_tests::undamped_elastic_rock();
    const material::RockLaw law = material::make_rock_law(p.material);
    Scaling                 s;
    {
      auto model = rockcut_tests::make_block(
        MPI_COMM_WORLD, 4e-3, 4e-3, n, n, rockcut_tests::hold_vertical);
      auto engine = rockcut_tests::make_engine(*model, law, p);
      engine->initialize();
      s.unscaled_step = engine->time_step();
    }
    p.explicit_solver.target_time_step_factor = factor;
    p.explicit_solver.target_time_step        = target;
    auto model                                = rockcut_tests::make_block(
      MPI_COMM_WORLD, 4e-3, 4e-3, n, n, rockcut_tests::hold_vertical);
    auto engine = rockcut_tests::make_engine(*model, law, p);
    engine->initialize();
    const auto report = engine->mass_scaling();
    s.step            = engine->time_step();
    s.largest_factor  = report.largest_factor;
    s.added_percent   = report.added_percent();
    s.reported_target = report.target_time_step;
    return s;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log               log;
  double                           coarse_target = 0;
  for (const unsigned int n : {8u, 16u})
    {
      const std::string label = std::to_string(n) + " x " + std::to_string(n);
      const Scaling     s     = scaling(n, f, 0);
      if (n == 8)
        coarse_target = s.step;
      log.check_relative(label + ": step = f x the unscaled step",
                         s.step,
                         f * s.unscaled_step,
                         1e-9);
      log.check_relative(label + ": reported target = the step",
                         s.reported_target,
                         s.step,
                         1e-12);
      log.check_relative(label + ": largest density factor f^2",
                         s.largest_factor,
                         f * f,
                         1e-9);
      log.check_relative(label + ": added mass 100 (f^2 - 1) %",
                         s.added_percent,
                         100 * (f * f - 1),
                         1e-9);
    }
  const Scaling fixed = scaling(16, 0, coarse_target);
  log.check_relative("16 x 16 at the 8 x 8 target step: factor (2 f)^2",
                     fixed.largest_factor,
                     4 * f * f,
                     1e-9);
  return log.exit_code();
}
