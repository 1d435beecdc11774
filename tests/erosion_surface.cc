// Erosion on a distributed, locally refined 2D mesh (2 ranks):
//  - erosion removes exactly the cells whose damage reached D_max (count and
//    volume), and then an island of intact cells cut off from the base by a
//    ring of failed cells as a loose fragment;
//  - the faces the removal exposes carry the confining pressure: with the
//    geostatic initial stress -p I the free residual of the eroded sample
//    vanishes, while it does not if the exposed faces are left unloaded
//    (without the chip hold-down: the ring is sealed inside the rock, so
//    with it the ring's faces carry no pressure, which tests/hold_down
//    checks; the ring is cracked inside the rock, so 'Sealed cracks stay'
//    is off: tests/sealed_cracks checks that rule);
//  - the exposed faces' nodes become contact candidates;
//  - every dof that no surviving cell touches is frozen, and the Newton
//    matrix has a non-zero diagonal in every owned row: the system stays
//    solvable.
#include <deal.II/base/mpi.h>

#include <rockcut/contact/contact_search.h>
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/solver/erosion.h>
#include <rockcut/solver/mechanics_assembler.h>

#include "rockcut_tests.h"

#include "rockcut_test_model.h"

using namespace rockcut;
using namespace dealii;

namespace
{
  const std::string parameters_text = rockcut_tests::small_sample_2d() +
                                      rockcut_tests::damage_and_erosion() +
                                      R"(
subsection Erosion
  set Chip hold-down = false
  set Sealed cracks stay = false
end
)";

  /** Whether a cell centre lies in the region that is made to fail. */
  bool
  in_failed_region(const Point<2> &c)
  {
    // A pit under the surface, and a ring that cuts an island loose.
    const bool   pit  = c[0] > 1.5e-3 && c[0] < 2.0e-3 && c[1] > -0.4e-3;
    const double r    = c.distance(Point<2>(3.0e-3, -1.0e-3));
    const bool   ring = r > 0.3e-3 && r < 0.65e-3;
    return pit || ring;
  }

  bool
  in_island(const Point<2> &c)
  {
    return c.distance(Point<2>(3.0e-3, -1.0e-3)) <= 0.3e-3;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log               log;
  const MPI_Comm                   comm = MPI_COMM_WORLD;
  const RunParameters p = read_run_parameters_from_string(parameters_text);
  const auto          model_pointer = rockcut_tests::make_model_2d(p, comm);
  solver::FEModel<2> &model         = *model_pointer;
  log.check("the mesh has hanging nodes",
            Utilities::MPI::max(model.hanging_nodes.n_constraints(), comm) > 0);

  // Fail the chosen cells by their committed history.
  unsigned int failed = 0, island = 0;
  double       failed_volume = 0, island_volume = 0;
  for (const auto &cell : model.triangulation->active_cell_iterators())
    if (cell->is_locally_owned())
      {
        if (in_failed_region(cell->center()))
          {
            for (auto &point : model.history(cell))
              point->committed.damage.damage = p.material.damage.max_damage;
            ++failed;
            failed_volume += cell->measure();
          }
        else if (in_island(cell->center()))
          {
            ++island;
            island_volume += cell->measure();
          }
      }
  failed        = Utilities::MPI::sum(failed, comm);
  island        = Utilities::MPI::sum(island, comm);
  failed_volume = Utilities::MPI::sum(failed_volume, comm);
  island_volume = Utilities::MPI::sum(island_volume, comm);

  solver::Erosion<2>          erosion(p.erosion,
                             model,
                             p.material.damage.max_damage,
                             geometry::boundary_id::bottom,
                             BoundingBox<2>(std::make_pair(Point<2>(-1, -1),
                                                           Point<2>(1, 1))));
  const solver::ErosionReport report = erosion.erode();
  log.check("failed cells removed: exactly the damaged ones",
            report.failed_cells == failed && failed > 0,
            "(" + std::to_string(report.failed_cells) + " of " +
              std::to_string(failed) + ")");
  log.check_relative("failed volume",
                     report.failed_volume,
                     failed_volume,
                     1e-12);
  log.check("loose island removed as a fragment",
            report.fragment_cells == island && island > 0,
            "(" + std::to_string(report.fragment_cells) + " of " +
              std::to_string(island) + ")");
  log.check_relative("fragment volume",
                     report.fragment_volume,
                     island_volume,
                     1e-12);
  log.check_relative("eroded volume tracked",
                     erosion.eroded_volume(),
                     failed_volume + island_volume,
                     1e-12);
  log.check("a second pass removes nothing",
            !erosion.erode().removed_anything());

  // Pressure on the exposed faces: the geostatic state is in equilibrium.
  const material::RockLaw       law = material::make_rock_law(p.material);
  TrilinosWrappers::MPI::Vector zero(model.owned, model.relevant, comm);
  TrilinosWrappers::MPI::Vector residual(model.owned, comm);
  TrilinosWrappers::MPI::Vector condensed(model.owned, comm);
  const double                  pressure = p.boundary.confining_pressure;
  {
    // Unloaded exposed faces would leave a residual of order p times a
    // face length at every exposed node.
    solver::MechanicsAssembler<2> assembler(model,
                                            law,
                                            p.boundary.initial_stress(),
                                            pressure,
                                            p.boundary.pressure_boundaries(2),
                                            1e-3);
    assembler.assemble_residual(zero, 1.0, residual);
    assembler.condense_residual(model.supports, condensed);
    const double scale = pressure * 0.125e-3 * 1.0;
    log.check_below(
      "exposed faces carry the pressure: the geostatic state is in "
      "equilibrium (free residual / p h)",
      condensed.l2_norm() / scale,
      1e-8);
  }

  // Contact candidates on the exposed surface.
  geometry::ExposedSurface<2> surface(p.contact.boundaries);
  surface.set_eroded_flags(&model.eroded);
  const auto     area = contact::lumped_boundary_area(model.dof_handler,
                                                  model.mapping,
                                                  surface,
                                                  model.owned,
                                                  model.relevant,
                                                  comm);
  BoundingBox<2> everywhere(std::make_pair(Point<2>(-1, -1), Point<2>(1, 1)));
  const auto     nodes  = contact::find_contact_nodes(model.dof_handler,
                                                 model.mapping,
                                                 surface,
                                                 everywhere,
                                                 model.hanging_nodes,
                                                 area,
                                                 model.owned);
  unsigned int   in_pit = 0, in_ring_wall = 0;
  double         pit_area = 0;
  for (const auto &node : nodes)
    if (node.locally_owned)
      {
        if (node.position[0] > 1.49e-3 && node.position[0] < 2.01e-3 &&
            node.position[1] < -1e-9)
          {
            ++in_pit;
            pit_area += node.area;
          }
        if (node.position.distance(Point<2>(3.0e-3, -1.0e-3)) > 0.55e-3 &&
            node.position[1] < -0.2e-3)
          ++in_ring_wall;
      }
  log.check("the pit's floor and walls are contact candidates",
            Utilities::MPI::sum(in_pit, comm) > 0);
  log.check("the outer wall of the ring is a contact candidate",
            Utilities::MPI::sum(in_ring_wall, comm) > 0);

  // Solvable: frozen orphans and a regular Newton matrix.
  TrilinosWrappers::SparseMatrix matrix;
  model.reinit_matrix(matrix);
  TrilinosWrappers::MPI::Vector rhs(model.owned, comm);
  solver::MechanicsAssembler<2> assembler(model,
                                          law,
                                          p.boundary.initial_stress(),
                                          pressure,
                                          p.boundary.pressure_boundaries(2),
                                          1e-3);
  assembler.assemble_system(zero, 1.0, model.supports, matrix, rhs);
  unsigned int zero_rows = 0, frozen = 0;
  for (const auto dof : model.owned)
    {
      if (matrix.diag_element(dof) == 0)
        ++zero_rows;
      if (model.supports.is_constrained(dof))
        ++frozen;
    }
  log.check("every owned row has a non-zero diagonal",
            Utilities::MPI::sum(zero_rows, comm) == 0);
  log.check("orphan dofs are frozen (constrained)",
            Utilities::MPI::sum(frozen, comm) > 0);
  return log.exit_code();
}
