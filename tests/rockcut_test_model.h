// The finite element model of a test's cut parameters, with the a priori
// refinement zones of its obstacle and path, as the simulator builds it.
#ifndef rockcut_test_model_h
#define rockcut_test_model_h

#include <rockcut/geometry/obstacle_setup.h>
#include <rockcut/geometry/refinement_zones.h>
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/solver/fe_model.h>

#include <memory>

namespace rockcut_tests
{
  /**
   * The 2D model of @p p on @p comm (cycle 0), refined around the groove,
   * the floor strip and the contact zone of the cutter's path.
   */
  inline std::unique_ptr<rockcut::solver::FEModel<2>>
  make_model_2d(const rockcut::RunParameters &p, const MPI_Comm comm)
  {
    using namespace rockcut;
    const auto obstacle = geometry::make_obstacle<2>(p.obstacle, p.cutter);
    const auto path     = geometry::make_obstacle_path<2>(p.obstacle, p.cutter);
    return std::make_unique<solver::FEModel<2>>(
      comm,
      p,
      geometry::make_refinement_zones(p.refinement, path, *obstacle),
      0);
  }
} // namespace rockcut_tests

#endif
