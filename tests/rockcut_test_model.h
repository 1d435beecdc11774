// The finite element model of a test's cut parameters, with the a priori
// refinement zones of its obstacle and path, as the simulator builds it.
#ifndef rockcut_test_model_h
#define rockcut_test_model_h

#include <rockcut/geometry/obstacle_setup.h>
#include <rockcut/geometry/refinement_zones.h>
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/solver/fe_model.h>
#include <rockcut/solver/mechanics_assembler.h>

#include <memory>

namespace rockcut_tests
{
  /**
   * The model of @p p in @p dim dimensions on @p comm (cycle 0), refined
   * around the groove, the floor strip and the contact zone of the
   * cutter's path.
   */
  template <int dim>
  std::unique_ptr<rockcut::solver::FEModel<dim>>
  make_model(const rockcut::RunParameters &p, const MPI_Comm comm)
  {
    using namespace rockcut;
    const auto obstacle = geometry::make_obstacle<dim>(p.obstacle, p.cutter);
    const auto path = geometry::make_obstacle_path<dim>(p.obstacle, p.cutter);
    return std::make_unique<solver::FEModel<dim>>(
      comm,
      p,
      geometry::make_refinement_zones(p.refinement, path, *obstacle),
      0);
  }

  /**
   * The assembler of @p model with the law @p law and the initial stress,
   * confining pressure and pressure boundaries of @p p, as the simulator
   * sets it up (apex stiffness 1e-3).
   */
  template <int dim>
  std::unique_ptr<rockcut::solver::MechanicsAssembler<dim>>
  make_assembler(rockcut::solver::FEModel<dim>    &model,
                 const rockcut::material::RockLaw &law,
                 const rockcut::RunParameters     &p)
  {
    return std::make_unique<rockcut::solver::MechanicsAssembler<dim>>(
      model,
      law,
      p.boundary.initial_stress(),
      p.boundary.confining_pressure,
      p.boundary.pressure_boundaries(dim),
      1e-3);
  }

  /** The 2D model of @p p on @p comm (make_model()). */
  inline std::unique_ptr<rockcut::solver::FEModel<2>>
  make_model_2d(const rockcut::RunParameters &p, const MPI_Comm comm)
  {
    return make_model<2>(p, comm);
  }
} // namespace rockcut_tests

#endif
