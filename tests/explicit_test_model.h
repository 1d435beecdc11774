// Models of the explicit-engine tests: a rectangular plane-strain block of
// square cells with chosen supports, an elastic rock, and the engine on it
// without obstacle or pressure.
#ifndef rockcut_explicit_test_model_h
#define rockcut_explicit_test_model_h

#include <deal.II/distributed/tria.h>

#include <deal.II/grid/grid_generator.h>

#include <rockcut/explicit/explicit_dynamics.h>
#include <rockcut/geometry/obstacle_setup.h>
#include <rockcut/material/rock_material.h>
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/solver/fe_model.h>

#include <functional>
#include <memory>
#include <string>

#include "rockcut_tests.h"

namespace rockcut_tests
{
  using namespace dealii;

  /**
   * An elastic rock (E 50 GPa, nu 0.25, 2680 kg/m^3; a 50 GPa yield
   * stress keeps it elastic), with @p extra appended to the parameters.
   */
  inline rockcut::RunParameters
  elastic_rock_parameters(const std::string &extra = "")
  {
    return rockcut::read_run_parameters_from_string(R"(
subsection Material
  set Density = 2680 kg/m^3
  subsection Elasticity
    set Young's modulus = 50 GPa
    set Poisson's ratio = 0.25
  end
  subsection Hardening
    set Table = 0 : 50 GPa
  end
end
)" + extra);
  }

  /**
   * The nx x ny block [0, length] x [0, height] of Q1 cells on @p comm,
   * with the supports that @p supports adds.
   */
  inline std::unique_ptr<rockcut::solver::FEModel<2>>
  make_block(const MPI_Comm                              comm,
             const double                                length,
             const double                                height,
             const unsigned int                          nx,
             const unsigned int                          ny,
             rockcut::solver::FEModel<2>::SupportBuilder supports)
  {
    auto mesh = std::make_unique<parallel::distributed::Triangulation<2>>(comm);
    GridGenerator::subdivided_hyper_rectangle(
      *mesh, {nx, ny}, Point<2>(0, 0), Point<2>(length, height), true);
    return std::make_unique<rockcut::solver::FEModel<2>>(comm,
                                                         std::move(mesh),
                                                         1,
                                                         std::move(supports));
  }

  /** The explicit engine on @p model without obstacle or pressure. */
  inline std::unique_ptr<rockcut::explicit_dynamics::ExplicitDynamics<2>>
  make_engine(rockcut::solver::FEModel<2>      &model,
              const rockcut::material::RockLaw &law,
              const rockcut::RunParameters     &p)
  {
    return std::make_unique<rockcut::explicit_dynamics::ExplicitDynamics<2>>(
      model,
      law,
      p.material.density,
      p.explicit_solver,
      SymmetricTensor<2, 3>(),
      0.0,
      std::set<types::boundary_id>(),
      nullptr,
      nullptr,
      std::set<types::boundary_id>(),
      BoundingBox<2>(),
      0.0);
  }

  /** elastic_rock_parameters() without bulk viscosity: nothing dissipates. */
  inline rockcut::RunParameters
  undamped_elastic_rock()
  {
    return elastic_rock_parameters(R"(
subsection Solver
  subsection Explicit
    set Linear bulk viscosity    = 0
    set Quadratic bulk viscosity = 0
  end
end
)");
  }

  /** Supports that hold the vertical displacement of every dof. */
  inline void
  hold_vertical(const DoFHandler<2>       &dof_handler,
                AffineConstraints<double> &constraints)
  {
    std::vector<types::global_dof_index> dofs(
      dof_handler.get_fe().n_dofs_per_cell());
    for (const auto &cell : dof_handler.active_cell_iterators())
      if (!cell->is_artificial())
        {
          cell->get_dof_indices(dofs);
          for (unsigned int i = 0; i < dofs.size(); ++i)
            if (dof_handler.get_fe().system_to_component_index(i).first == 1 &&
                !constraints.is_constrained(dofs[i]))
              constraints.add_line(dofs[i]);
        }
  }

  /**
   * A rigid cylinder (2D 'sphere', R = 1 mm) pressed @p depth (with unit)
   * into a 4 x 2 mm plane-strain block of Carthage limestone at 2 m/s, one
   * groove level (0.125 mm cells), explicit dynamics; append @p extra to
   * change entries. The rock is smooth_rock(), so that two integrators
   * (or two partitions) of the same problem must agree to their own
   * accuracy.
   */
  inline std::string
  explicit_indentation(const std::string &depth, const std::string &extra)
  {
    return small_sample_2d() +
           "include " SOURCE_DIR "/../prm/carthage_limestone.prm\n" +
           smooth_rock() + R"(
subsection Mesh refinement
  set Band depth margin = 0.3 mm
end
subsection Obstacle
  set Type = sphere
  set Sphere radius = 1 mm
  set Position x = 2 mm
  set Indentation depth = )" +
           depth + R"(
end
subsection Contact
  set Search margin = 0.3 mm
end
subsection Loading
  set Cutter speed = 2 m/s
end
subsection Solver
  set Time integration = explicit
  subsection Explicit
    set Contact stiffness factor = 2
  end
end
subsection Output
  set Visualization format = none
end
)" + extra;
  }

  /**
   * prm/paper_fem_2d.prm (damage, erosion, friction, pressure) with a 1 mm
   * cut at @p speed, explicit, mass-scaled to a 0.1 us step, with the
   * entries of @p extra appended.
   */
  inline std::string
  explicit_cut(const std::string &speed, const std::string &extra = "")
  {
    return "include " SOURCE_DIR R"(/../prm/paper_fem_2d.prm
subsection Cutter
  set Cut length = 1 mm
end
subsection Loading
  set Cutter speed = )" +
           speed + R"(
end
subsection Solver
  set Time integration = explicit
  subsection Explicit
    set Target time step = 0.1 us
    set Target time step factor = 0
  end
end
subsection Output
  set Visualization format = none
end
)" + extra;
  }

  /**
   * A sharp PDC cutter (20 deg back-rake, edge radius 20 um) 15 um deep
   * in the elastic 4 x 2 mm block of small_sample_2d() (0.125 mm cells at
   * the surface), moved 20 um at 1 m/s, explicit with a fixed 0.01 us step
   * and local damping 0.8, with the entries of @p extra appended.
   */
  inline std::string
  sharp_corner_on_elastic_block(const std::string &extra)
  {
    return small_sample_2d() +
           "include " SOURCE_DIR "/../prm/carthage_limestone.prm\n" +
           elastic_rock() + smooth_rock() + R"(
subsection Cutter
  set Chamfer size    = 0 mm
  set Back rake angle = 20 deg
  set Edge radius     = 0.02 mm
  set Depth of cut    = 0.015 mm
  set Cut length      = 0.02 mm
end
subsection Erosion
  set Enable erosion = false
end
subsection Boundary conditions
  set Confining pressure = 0 psi
end
subsection Loading
  set Cutter speed = 1 m/s
end
subsection Solver
  set Time integration = explicit
  subsection Explicit
    set Ramp time        = 10 us
    set Local damping    = 0.8
    set Target time step = 0.01 us
    set Target time step factor = 0
    set Output interval  = 20
  end
end
subsection Output
  set Visualization format = none
end
)" + extra;
  }

  /** The support point and the component of each owned dof (Q1). */
  struct DofPoint
  {
    Point<2>     point;
    unsigned int component = 0;
  };

  /** The owned dofs of @p model by their local index in @p layout. */
  inline std::vector<DofPoint>
  owned_dof_points(const rockcut::solver::FEModel<2>              &model,
                   const rockcut::explicit_dynamics::DofLayout<2> &layout)
  {
    std::vector<DofPoint>                points(model.owned.n_elements());
    std::vector<types::global_dof_index> dofs(model.fe.n_dofs_per_cell());
    for (const auto &cell : model.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          cell->get_dof_indices(dofs);
          for (unsigned int i = 0; i < dofs.size(); ++i)
            if (model.owned.is_element(dofs[i]))
              {
                const auto pair = model.fe.system_to_component_index(i);
                points[layout.local_index(dofs[i])] = {
                  cell->vertex(pair.second), pair.first};
              }
        }
    return points;
  }

  /**
   * A rigid 1 mm cylinder (the obstacle type sphere in 2D) at the origin,
   * for the tests of the crushed particles.
   */
  inline std::unique_ptr<rockcut::geometry::Obstacle<2>>
  cylinder_obstacle()
  {
    const rockcut::RunParameters p =
      rockcut::read_run_parameters_from_string(R"(
subsection Obstacle
  set Type = sphere
  set Sphere radius = 1 mm
end
)");
    return rockcut::geometry::make_obstacle<2>(p.obstacle, p.cutter);
  }
} // namespace rockcut_tests

#endif
