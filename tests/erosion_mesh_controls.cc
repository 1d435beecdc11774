// The erosion's shape-based mesh controls ('Erosion/Jacobian limit' and
// 'Erosion/Time step limit'), on an elastic 4 x 4 mm block of 0.25 mm
// cells with no crack and no plastic strain. A shape callback stands for
// the explicit engine's measurement and gives three marked cells:
//  - a folding cell (det F 0.15, time step ratio 0.9),
//  - a sheared cell (det F 0.98, time step ratio 0.25),
//  - a mildly distorted cell (det F 0.5, time step ratio 0.5);
// every other cell is undistorted. The callback gives the three cells mean
// pressures of 40, 100 and 7 MPa and every other cell 20 MPa. Checks,
// counted over the ranks:
//  - with the limits 0.2 and 0.3 one pass removes the folding and the
//    sheared cell, both counted as distortion removals, and keeps the
//    mildly distorted one;
//  - the removals' tally: two cells of the shape limits, their volume, and
//    the volume-weighted mean pressure they carried, 70 MPa (1e-12); none
//    by cracks or by the distortion limit;
//  - with the time step limit 0 only the folding cell goes;
//  - with both limits 0 nothing goes;
//  - the controls apply outside the erodible region too ('groove band'
//    reduced to the block's upper half): they are mesh controls, and a
//    cell that can no longer be computed stops the run wherever it is;
//  - without a callback (the quasi-static engine) nothing goes.
#include <deal.II/base/mpi.h>

#include <rockcut/parameters/run_parameters.h>
#include <rockcut/solver/erosion.h>

#include "rockcut_tests.h"

#include "rockcut_test_model.h"

using namespace rockcut;
using namespace dealii;

namespace
{
  /** The block with the limits @p jacobian and @p time_step. */
  RunParameters
  block(const double jacobian, const double time_step)
  {
    return read_run_parameters_from_string(
      rockcut_tests::small_sample_2d() + rockcut_tests::elastic_rock() +
      rockcut_tests::damage_and_erosion() + R"(
subsection Rock sample
  set Height = 4 mm
end
subsection Mesh refinement
  set Groove refinement levels = 0
end
subsection Erosion
  set Jacobian limit = )" +
      std::to_string(jacobian) + R"(
  set Time step limit = )" +
      std::to_string(time_step) + R"(
end
)");
  }

  /** Which marked cell (0 folding, 1 sheared, 2 mild) @p c is, or -1. */
  int
  marked(const Point<2> &c, const double depth)
  {
    for (int k = 0; k < 3; ++k)
      if (std::abs(c[0] - (0.625e-3 + k * 1e-3)) < 1e-6 &&
          std::abs(c[1] + depth) < 1e-6)
        return k;
    return -1;
  }

  /** The measured shapes: the marked cells at @p depth, else undistorted. */
  solver::CellShape
  shape(const Triangulation<2>::active_cell_iterator &cell, const double depth)
  {
    solver::CellShape s;
    switch (marked(cell->center(), depth))
      {
        case 0:
          s = {0.15, 0.9, 40e6};
          break;
        case 1:
          s = {0.98, 0.25, 100e6};
          break;
        case 2:
          s = {0.5, 0.5, 7e6};
          break;
        default:
          s.pressure = 20e6;
          break;
      }
    return s;
  }

  /** What one pass removed: eroded marked cells and the report. */
  struct Outcome
  {
    std::array<unsigned int, 3> removed = {{0, 0, 0}};
    unsigned int                total   = 0;
    solver::ErosionReport       report;
    /** The tallies by cause: cracks, distortion limit, shape limits. */
    std::array<solver::RemovalTally, 3> tallies;
  };

  /**
   * One erosion pass with the limits, marked cells at @p depth (m below
   * the top), the erodible region the upper half of the block.
   */
  Outcome
  pass(const double jacobian,
       const double time_step,
       const double depth,
       const bool   with_callback = true)
  {
    const RunParameters p     = block(jacobian, time_step);
    const auto          model = rockcut_tests::make_model_2d(p, MPI_COMM_WORLD);
    solver::Erosion<2>  erosion(
      p.erosion,
      *model,
      p.material.damage.max_damage,
      geometry::boundary_id::bottom,
      BoundingBox<2>(std::make_pair(Point<2>(-1, -2e-3), Point<2>(1, 1))));
    Outcome outcome;
    if (with_callback)
      outcome.report = erosion.erode(
        [depth](const auto &cell) { return shape(cell, depth); });
    else
      outcome.report = erosion.erode();
    outcome.tallies = {{erosion.removals(solver::RemovalCause::crack),
                        erosion.removals(solver::RemovalCause::strain_limit),
                        erosion.removals(solver::RemovalCause::shape_limit)}};
    for (const auto &cell : model->triangulation->active_cell_iterators())
      if (cell->is_locally_owned() && model->is_eroded(cell))
        {
          ++outcome.total;
          const int k = marked(cell->center(), depth);
          if (k >= 0)
            ++outcome.removed[k];
        }
    for (auto &n : outcome.removed)
      n = Utilities::MPI::sum(n, MPI_COMM_WORLD);
    outcome.total = Utilities::MPI::sum(outcome.total, MPI_COMM_WORLD);
    return outcome;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log               log;
  const double                     upper = 1.125e-3, lower = 3.125e-3;

  const Outcome both = pass(0.2, 0.3, upper);
  log.check("both limits: the folding and the sheared cell go, the mild one "
            "stays, nothing else",
            both.removed[0] == 1 && both.removed[1] == 1 &&
              both.removed[2] == 0 && both.total == 2);
  log.check("both limits: the removals are counted as distortion",
            both.report.distortion_cells == 2 && both.report.failed_cells == 2);
  const solver::RemovalTally &shaped = both.tallies[2];
  log.check("both limits: the tally has the two cells of the shape limits, "
            "their volume and mean pressure 70 MPa",
            shaped.cells == 2 &&
              std::abs(shaped.volume - 2 * 0.25e-3 * 0.25e-3) < 1e-20 &&
              std::abs(shaped.mean_pressure() / 70e6 - 1) < 1e-12);
  log.check("both limits: no removal tallied to cracks or the distortion "
            "limit",
            both.tallies[0].cells == 0 && both.tallies[1].cells == 0 &&
              std::isnan(both.tallies[0].mean_pressure()));

  const Outcome jacobian_only = pass(0.2, 0, upper);
  log.check("Jacobian limit only: only the folding cell goes",
            jacobian_only.removed[0] == 1 && jacobian_only.total == 1);

  const Outcome none = pass(0, 0, upper);
  log.check("both limits 0: nothing goes", none.total == 0);

  const Outcome outside = pass(0.2, 0.3, lower);
  log.check("outside the erodible region: the folding and the sheared cell "
            "go too",
            outside.removed[0] == 1 && outside.removed[1] == 1 &&
              outside.total == 2);

  const Outcome quasi_static = pass(0.2, 0.3, upper, false);
  log.check("without a shape callback: nothing goes", quasi_static.total == 0);
  return log.exit_code();
}
