// The pre-cut groove (Cutter/Pre-cut groove): the main job's cut
// (prm/paper_fem_2d.prm) started at x = 2 mm, at the end of a groove that
// the cutter's profile swept from the face x = 0. Checks, against values
// computed here apart from the removal:
//  - the cells removed cover the area A the profile swept inside the
//    sample, A = int_{-DOC}^{0} x_f(y) dy with x_f(y) the profile's front at
//    height y (found by bisection on the cutter's signed distance), and
//    differ from it by less than a quarter of the groove's boundary length
//    times the largest removed cell's diagonal;
//  - every removed cell is a groove-band cell (the band reaches back to
//    x = 0: no coarse cell is cut);
//  - no surviving vertex lies inside the cutter at its start, and every
//    removed cell has a vertex that an earlier placement of the cutter at
//    the depth contains (placements every 1/8 of the smallest cell);
//  - the cutter starts at the depth (load parameter 1 at t = 0);
//  - the removed cells do not count as cut;
//  - the groove is open to the mud: its faces carry the confining pressure
//    p, so the geostatic state stays at rest (after 20 steps every nodal
//    speed is below 1e-3 of p/(rho c_p), the particle speed of the
//    pressure wave that an unloaded groove face would start);
//  - a 0.1 mm cut from there passes its self-checks (energy balance,
//    quasi-static, no penetration), and the cutter pushes the rock in every
//    record once it has moved one groove-band cell.
#include <deal.II/base/mpi.h>

#include <rockcut/explicit/explicit_run.h>
#include <rockcut/geometry/rock_sample.h>
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/solver/simulator.h>

#include <cmath>

#include "explicit_test_model.h"

using namespace rockcut;
using namespace dealii;

namespace
{
  const std::string settings = R"(
subsection Cutter
  set Initial position = 2 mm
  set Pre-cut groove   = true
  set Cut length       = 0.1 mm
end
subsection Output
  set Visualization format = none
end
)";

  /** The front x_f(y) of @p cutter at height @p y (it has a point there). */
  double
  profile_front(const geometry::Obstacle<2> &cutter, const double y)
  {
    // From a point inside (just above the lowest point's height the
    // profile's front lies within 1 mm of the lowest point) to one ahead.
    double inside = cutter.translation()[0] - 1e-3, outside = inside + 4e-3;
    for (double x = outside; x > inside; x -= 1e-6)
      if (cutter.signed_distance(Point<2>(x, y)) <= 0)
        {
          inside = x;
          break;
        }
    outside = inside + 1e-6;
    for (unsigned int k = 0; k < 40; ++k)
      {
        const double mid = 0.5 * (inside + outside);
        (cutter.signed_distance(Point<2>(mid, y)) <= 0 ? inside : outside) =
          mid;
      }
    return inside;
  }

  /** The swept area inside the sample x >= 0, above the depth of cut. */
  double
  swept_area(const geometry::Obstacle<2> &cutter, const double depth)
  {
    const unsigned int n    = 400;
    double             area = 0;
    for (unsigned int k = 0; k < n; ++k)
      {
        const double y = -depth + (k + 0.5) * depth / n;
        area += std::max(0.0, profile_front(cutter, y)) * depth / n;
      }
    return area;
  }

  /** Whether the cutter at the depth, moved back by s >= 0, contains x. */
  bool
  contained_earlier(geometry::Obstacle<2> &cutter,
                    const Point<2>        &x,
                    const double           step)
  {
    const Tensor<1, 2> start = cutter.translation();
    for (double s = 0; s <= start[0] + 1e-3; s += step)
      if (cutter.signed_distance(Point<2>(x[0] + s, x[1])) <= step)
        return true;
    return false;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log               log;
  RunParameters                    p = read_run_parameters_from_string(
    "include " SOURCE_DIR "/../prm/paper_fem_2d.prm\n" + settings);
  p.output.screen = false;

  explicit_dynamics::ExplicitCycle<2> c(p, MPI_COMM_WORLD, 0);
  log.check("the cutter starts at the depth (load parameter 1 at t = 0)",
            c.motion.load_parameter(0) == 1.0);
  c.obstacle->set_translation(c.path.translation(1));
  double removed = 0, diagonal = 0;
  bool   clear = true, swept = true;
  for (const auto &cell : c.model.triangulation->active_cell_iterators())
    {
      if (!cell->is_locally_owned())
        continue;
      if (!c.model.is_eroded(cell))
        {
          for (const unsigned int v : cell->vertex_indices())
            clear = clear && c.obstacle->signed_distance(cell->vertex(v)) >=
                               -1e-12 * c.model.h_min;
          continue;
        }
      removed += cell->measure();
      diagonal = std::max(diagonal, cell->diameter());
      bool any = false;
      for (const unsigned int v : cell->vertex_indices())
        any =
          any ||
          contained_earlier(*c.obstacle, cell->vertex(v), c.model.h_min / 8);
      swept = swept && any;
    }
  removed            = Utilities::MPI::sum(removed, MPI_COMM_WORLD);
  diagonal           = Utilities::MPI::max(diagonal, MPI_COMM_WORLD);
  const double depth = p.cutter.depth_of_cut;
  const double area  = swept_area(*c.obstacle, depth);
  // The groove's boundary in the sample: its floor, its end and the face
  // x = 0 (bounded by the floor's length plus twice the depth and the
  // profile's reach ahead of the lowest point).
  const double boundary = profile_front(*c.obstacle, -1e-9) + 2 * depth + 1e-3;
  log.check("cells were removed before the first step", c.precut_cells > 0);
  log.check_below("|removed area - swept area| / (boundary x diagonal)",
                  std::abs(removed - area) / (boundary * diagonal),
                  0.25);
  const double band_cell = geometry::groove_cell_size(p.sample, p.refinement);
  log.check_below("largest removed cell / groove-band cell (diagonals)",
                  diagonal / (std::sqrt(2.) * band_cell),
                  1 + 1e-9);
  log.check("no surviving vertex inside the cutter at its start",
            Utilities::MPI::min(clear ? 1 : 0, MPI_COMM_WORLD) == 1);
  log.check("every removed cell has a vertex the cutter swept",
            Utilities::MPI::min(swept ? 1 : 0, MPI_COMM_WORLD) == 1);
  log.check("the removed cells do not count as cut",
            c.erosion.eroded_volume() == 0);

  c.dynamics.initialize();
  for (unsigned int k = 0; k < 20; ++k)
    c.dynamics.step();
  const auto &v     = c.dynamics.velocity();
  double      speed = 0;
  for (unsigned int i = 0; i < v.locally_owned_size(); ++i)
    speed = std::max(speed, std::abs(v.local_element(i)));
  speed = Utilities::MPI::max(speed, MPI_COMM_WORLD);
  const material::IsotropicElasticity elastic(p.material.elasticity);
  const double                        c_p =
    std::sqrt((elastic.bulk_modulus() + 4 * elastic.shear_modulus() / 3) /
              p.material.density);
  const double wave =
    p.boundary.confining_pressure / (p.material.density * c_p);
  log.check_below("geostatic rest: max nodal speed / (p/(rho c_p))",
                  speed / wave,
                  1e-3);

  const solver::RunResult result =
    solver::run_simulation(p, MPI_COMM_WORLD, false);
  for (const auto &check : result.checks)
    log.check("self-check " + check.name, check.passed);
  bool in_contact = true;
  for (const auto &record : result.steps)
    if (record.cut_distance > band_cell)
      in_contact = in_contact && record.cutting_force > 0;
  log.check("the cutter pushes the rock in every record after one groove "
            "cell of travel (Fc > 0)",
            in_contact);
  return log.exit_code();
}
