// The floor strip of the a priori refinement (2 ranks): with "Floor
// refinement levels = 1" every cell that reaches into the strip of "Floor
// band half-thickness" about the depth of cut, along the groove band, is
// half the groove cell, while the groove band above the strip keeps the
// groove cell; with the default 0 the strip's cells are groove cells. The
// strip is the only place the cell count grows, and the mesh still carries
// the hanging-node constraints of a distributed, locally refined mesh.
#include <deal.II/base/mpi.h>

#include <rockcut/parameters/run_parameters.h>
#include <rockcut/solver/fe_model.h>

#include "rockcut_tests.h"

#include "rockcut_test_model.h"

using namespace rockcut;
using namespace dealii;

namespace
{
  const std::string parameters_text = rockcut_tests::small_sample_2d() + R"(
subsection Mesh refinement
  set Floor band half-thickness = 0.05 mm
end
subsection Cutter
  set Depth of cut = 0.45 mm
end
)";

  /** The groove cell of parameters_text: Coarse cell size / 2^1, in m. */
  const double groove_cell = 0.25e-3 / 2;

  /** Cell sizes found in the parts of the mesh the test looks at, in m. */
  struct ZoneSizes
  {
    double       floor_min = 1, floor_max = 0;
    double       above_min = 1, above_max = 0;
    unsigned int n_cells = 0, n_hanging = 0;
  };

  /** Build the model with @p floor_levels and measure its cells. */
  ZoneSizes
  measure(const unsigned int floor_levels)
  {
    const MPI_Comm comm = MPI_COMM_WORLD;
    RunParameters  p    = read_run_parameters_from_string(parameters_text);
    p.refinement.floor_levels       = floor_levels;
    const double half               = p.refinement.floor_half_thickness;
    const double depth              = p.cutter.depth_of_cut;
    const auto   model_pointer      = rockcut_tests::make_model_2d(p, comm);
    const solver::FEModel<2> &model = *model_pointer;

    ZoneSizes s;
    for (const auto &cell : model.triangulation->active_cell_iterators())
      if (cell->is_locally_owned())
        {
          // Only cells well inside the band along x, away from its ends.
          const Point<2> c = cell->center();
          if (c[0] < 1.0e-3 || c[0] > 2.0e-3)
            continue;
          const double top    = c[1] + cell->extent_in_direction(1) / 2;
          const double bottom = c[1] - cell->extent_in_direction(1) / 2;
          const double size   = cell->extent_in_direction(1);
          const double tol    = 1e-9;
          if (bottom < -(depth - half) - tol && top > -(depth + half) + tol)
            {
              s.floor_min = std::min(s.floor_min, size);
              s.floor_max = std::max(s.floor_max, size);
            }
          else if (bottom > -(depth - half) + groove_cell)
            {
              s.above_min = std::min(s.above_min, size);
              s.above_max = std::max(s.above_max, size);
            }
        }
    s.floor_min = Utilities::MPI::min(s.floor_min, comm);
    s.floor_max = Utilities::MPI::max(s.floor_max, comm);
    s.above_min = Utilities::MPI::min(s.above_min, comm);
    s.above_max = Utilities::MPI::max(s.above_max, comm);
    s.n_cells   = model.triangulation->n_global_active_cells();
    s.n_hanging =
      Utilities::MPI::sum(model.hanging_nodes.n_constraints(), comm);
    return s;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log               log;
  const double                     groove = groove_cell;
  const double                     tol    = 1e-6 * groove;

  const ZoneSizes plain = measure(0);
  log.check_relative("no floor levels: the strip's cells are groove cells "
                     "(largest)",
                     plain.floor_max,
                     groove,
                     1e-9);
  log.check_relative("no floor levels: the strip's cells are groove cells "
                     "(smallest)",
                     plain.floor_min,
                     groove,
                     1e-9);

  const ZoneSizes floor = measure(1);
  log.check("one floor level: every cell reaching into the strip is half a "
            "groove cell",
            std::abs(floor.floor_max - groove / 2) < tol &&
              std::abs(floor.floor_min - groove / 2) < tol,
            "(sizes " + rockcut_tests::rounded(floor.floor_min) + " to " +
              rockcut_tests::rounded(floor.floor_max) + " m)");
  log.check("one floor level: the band above the strip keeps the groove cell",
            std::abs(floor.above_max - groove) < tol &&
              std::abs(floor.above_min - groove) < tol,
            "(sizes " + rockcut_tests::rounded(floor.above_min) + " to " +
              rockcut_tests::rounded(floor.above_max) + " m)");
  log.check("the floor strip adds cells",
            floor.n_cells > plain.n_cells,
            "(" + std::to_string(floor.n_cells) + " against " +
              std::to_string(plain.n_cells) + ")");
  log.check("the refined mesh has hanging nodes", floor.n_hanging > 0);
  return log.exit_code();
}
