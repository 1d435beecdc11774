// The PDC cutter's exact signed distance, closest point and normal at
// hand-computed points, in 2D (cross-section) and 3D (solid of revolution),
// for a cutter with D = 16 mm, d = 3 mm, a 0.4 mm x 45 deg chamfer and a
// 20 deg back-rake; plus the sphere and flat punch, ray gaps, and the 2D
// cutter's build-up wedge of crushed rock. Also the block sample's 'Mesh
// line depth': a row boundary at the given depth, rows of about the coarse
// cell size.
#include <deal.II/grid/tria.h>

#include <rockcut/geometry/obstacle.h>
#include <rockcut/geometry/pdc_cutter.h>
#include <rockcut/geometry/rock_sample.h>

#include <set>

#include "rockcut_tests.h"

using namespace rockcut;
using namespace dealii;

namespace
{
  const double mm = 1e-3;

  geometry::CutterParameters
  cutter_parameters()
  {
    geometry::CutterParameters p;
    p.diameter        = 16 * mm;
    p.thickness       = 3 * mm;
    p.chamfer_size    = 0.4 * mm;
    p.chamfer_angle   = M_PI / 4;
    p.back_rake_angle = 20 * M_PI / 180;
    p.edge_radius     = 0;
    return p;
  }

  // Hand computation (see the comments at each point). With theta = 20 deg
  // the axis into the body is b = (-cos, sin) and the face's up vector is
  // t = (sin, cos). The lowest point is the chamfer/barrel edge, local
  // (a, s) = (0.4, -8) mm, placed at the origin, so the face centre is
  // C = -0.4 b + 8 t = (3.112037, 7.380734) mm.
  const double c20 = std::cos(20 * M_PI / 180), s20 = std::sin(20 * M_PI / 180);

  template <int dim>
  Point<dim>
  world(const double a, const double s, const double z = 0)
  {
    Point<dim> x;
    x[0] = (0.4 * c20 + 8 * s20 - a * c20 + s * s20) * mm;
    x[1] = (-0.4 * s20 + 8 * c20 + a * s20 + s * c20) * mm;
    if (dim == 3)
      x[2] = z * mm;
    return x;
  }

  template <int dim>
  Tensor<1, dim>
  direction(const double na, const double ns)
  {
    Tensor<1, dim> n;
    n[0] = -na * c20 + ns * s20;
    n[1] = na * s20 + ns * c20;
    return n;
  }

  template <int dim>
  void
  check_point(rockcut_tests::Log            &log,
              const geometry::Obstacle<dim> &body,
              const std::string             &label,
              const Point<dim>              &x,
              const double                   distance,
              const Tensor<1, dim>          &normal)
  {
    const auto p = body.project(x);
    log.check_below(label + ": signed distance",
                    std::abs(p.signed_distance - distance),
                    1e-12);
    log.check_below(label + ": normal", (p.normal - normal).norm(), 1e-9);
    // The closest point lies at distance |d| from x, back along the normal.
    log.check_below(label + ": closest point",
                    (p.closest_point - (x - distance * normal)).norm(),
                    1e-12);
  }

  template <int dim>
  void
  check_cutter(rockcut_tests::Log &log)
  {
    const geometry::PDCCutter<dim> cutter(cutter_parameters());
    const std::string              d = std::to_string(dim) + "D cutter";
    log.check_below(d + ": lowest point at the origin",
                    std::abs(cutter.signed_distance(Point<dim>())),
                    1e-15);
    // 0.5 mm in front of the face centre: distance 0.5, normal -b.
    check_point<dim>(log,
                     cutter,
                     d + ", ahead of the face",
                     world<dim>(-0.5, 0),
                     0.5 * mm,
                     direction<dim>(-1, 0));
    // 0.1 mm off the chamfer midpoint (0.2, -7.8) along its outward normal
    // (-1, -1)/sqrt2: distance 0.1, normal (sin 25, -cos 25).
    const double r = 0.1 / std::sqrt(2.0);
    check_point<dim>(log,
                     cutter,
                     d + ", off the chamfer",
                     world<dim>(0.2 - r, -7.8 - r),
                     0.1 * mm,
                     direction<dim>(-1 / std::sqrt(2.0), -1 / std::sqrt(2.0)));
    // Inside, 1 mm behind the face: distance -1, normal -b.
    check_point<dim>(log,
                     cutter,
                     d + ", inside",
                     world<dim>(1, 0),
                     -1 * mm,
                     direction<dim>(-1, 0));
    // 0.3 mm below the barrel: distance 0.3, normal -t.
    check_point<dim>(log,
                     cutter,
                     d + ", below the barrel",
                     world<dim>(2, -8.3),
                     0.3 * mm,
                     direction<dim>(0, -1));
    // In the normal cone of the chamfer/barrel edge, 0.2 mm along the
    // bisector (-0.382683, -0.923880).
    const double ba = -0.38268343236, bs = -0.92387953251;
    check_point<dim>(log,
                     cutter,
                     d + ", off the lowest edge",
                     world<dim>(0.4 + 0.2 * ba, -8 + 0.2 * bs),
                     0.2 * mm,
                     direction<dim>(ba, bs));
  }

  void
  check_cutter_3d_off_plane(rockcut_tests::Log &log)
  {
    const geometry::PDCCutter<3> cutter(cutter_parameters());
    // In the face plane, 8.5 mm from the axis along z: the nearest profile
    // point is the chamfer/barrel edge (0.4, 8) of the meridian, at
    // distance sqrt(0.4^2 + 0.5^2); normal (-0.4, 0.5)/0.640312 in (a, r).
    const double length = std::sqrt(0.16 + 0.25);
    Tensor<1, 3> normal = direction<3>(-0.4 / length, 0);
    normal[2]           = 0.5 / length;
    check_point<3>(log,
                   cutter,
                   "3D cutter, beside the face rim",
                   world<3>(0, 0, 8.5),
                   length * mm,
                   normal);
    // Groove half-width at DOC 1.27 mm: the disc of radius 8 at the
    // chamfer/barrel edge reaches sqrt(8^2 - (8 - 1.27/cos20)^2) sideways to
    // first order; the exact value is larger because the barrel rises behind.
    const double chord = std::sqrt(64 - std::pow(8 - 1.27 / c20, 2)) * mm;
    const double width = cutter.groove_half_width(1.27 * mm);
    log.check("3D cutter: groove half-width at 1.27 mm within 10% of the chord",
              width >= chord * 0.98 && width <= chord * 1.1,
              "(" + std::to_string(width) + " vs " + std::to_string(chord) +
                ")");
  }

  template <int dim>
  void
  check_rounded_cutter(rockcut_tests::Log &log)
  {
    auto p        = cutter_parameters();
    p.edge_radius = 0.05 * mm;
    const geometry::PDCCutter<dim> cutter(p);
    const std::string              d = std::to_string(dim) + "D rounded cutter";
    // The lowest point stays at the origin; below it the surface is the
    // arc's bottom, with a horizontal tangent.
    Point<dim> below;
    below[1] = -0.1 * mm;
    Tensor<1, dim> down;
    down[1] = -1;
    check_point<dim>(
      log, cutter, d + ", below the lowest point", below, 0.1 * mm, down);
    // Away from the edges the faces stay flat: along the face normal the
    // distance grows one to one and the normal is the face's. (The faces
    // shift slightly, since the lowest point of the rounded edge is higher
    // than the sharp corner.)
    const auto face_a = cutter.project(world<dim>(-0.5, 0));
    const auto face_b = cutter.project(world<dim>(-0.7, 0));
    log.check_below(d + ": flat face, distance grows along its normal",
                    std::abs(face_b.signed_distance - face_a.signed_distance -
                             0.2 * mm),
                    1e-12);
    log.check_below(d + ": flat face, normal",
                    (face_a.normal - direction<dim>(-1, 0)).norm(),
                    1e-9);
    const auto barrel = cutter.project(world<dim>(2, -8.3));
    log.check_below(d + ": barrel, normal",
                    (barrel.normal - direction<dim>(0, -1)).norm(),
                    1e-9);
    // On the arc of the chamfer/barrel edge the normal turns continuously:
    // between the barrel's and the chamfer's normals.
    const auto q = cutter.project(
      Point<dim>(below + 0.1 * mm * direction<dim>(-0.3827, -0.9239)));
    const double na = -q.normal * direction<dim>(1, 0);
    log.check(d + ": normal on the edge arc lies between the faces' normals",
              q.normal * direction<dim>(0, -1) > 0.9 && na > 0);
  }

  void
  check_simple_obstacles(rockcut_tests::Log &log)
  {
    geometry::SphereObstacle<3> sphere(0.6);
    sphere.set_translation(Tensor<1, 3>({0.5, -0.01, 0.0}));
    Tensor<1, 3> up({0, 1, 0});
    // step-42's sphere: centre (0.5, 0.59), radius 0.6; at x = 0.7 the lower
    // surface is at 0.59 - sqrt(0.36 - 0.04).
    const double expected = 0.59 - std::sqrt(0.32);
    log.check_below("sphere: vertical gap from the surface",
                    std::abs(sphere.distance_along(Point<3>(0.7, 0, 0), up) -
                             expected),
                    1e-12);
    log.check("sphere: vertical ray that misses",
              std::isinf(sphere.distance_along(Point<3>(1.2, 0, 0), up)));
    geometry::FlatPunchObstacle<2> punch(1.0, 0, 0.5);
    check_point<2>(log,
                   punch,
                   "punch, below the face",
                   Point<2>(0.3, -0.2),
                   0.2,
                   Tensor<1, 2>({0, -1}));
    check_point<2>(log,
                   punch,
                   "punch, off the corner",
                   Point<2>(1.3, -0.4),
                   0.5,
                   Tensor<1, 2>({0.6, -0.8}));
    check_point<2>(log,
                   punch,
                   "punch, inside",
                   Point<2>(0.9, 0.2),
                   -0.1,
                   Tensor<1, 2>({1, 0}));
  }

  /**
   * The build-up wedge (2D, t = 0.2 mm, DOC 1.27 mm): the triangle of the
   * lowest point A (the origin), the face point F at the original surface
   * and the point D = F + t n_face (n_face = -b, forward and down). Points
   * in front of its front edge AD see it, points off the face above it see
   * the bare cutter, and a vanishing wedge changes nothing.
   */
  void
  check_build_up(rockcut_tests::Log &log)
  {
    geometry::CutterParameters p = cutter_parameters();
    p.depth_of_cut               = 1.27 * mm;
    p.build_up_thickness         = 0.2 * mm;
    const geometry::PDCCutter<2> cutter(p);
    log.check("build-up: the wedge exists", cutter.build_up() != nullptr);
    // F: a = 0 and height 1.27 mm: s = (1.27 - C_y) / cos20 mm.
    const double       s_top = (1.27 - (-0.4 * s20 + 8 * c20)) / c20;
    const Point<2>     F     = world<2>(0, s_top);
    const Point<2>     D     = world<2>(-0.2, s_top);
    const Tensor<1, 2> along = D / D.norm(); // A is the origin
    const Tensor<1, 2> n({along[1], -along[0]});
    // A point 0.05 mm in front of AD, at 0.8 of its length: there AD lies
    // in front of the face (the lower part of AD runs inside the chamfer),
    // and the face is 0.13 mm away.
    const Point<2> front = Point<2>(0.8 * D + 0.05 * mm * n);
    check_point<2>(
      log, cutter, "build-up: in front of its front edge", front, 0.05 * mm, n);
    // Beyond D along the face normal: the wedge's corner D is nearest.
    const Point<2> ahead = D + 0.1 * mm * direction<2>(-1, 0);
    log.check_below("build-up: ahead of its top corner, distance",
                    std::abs(cutter.project(ahead).signed_distance - 0.1 * mm),
                    1e-12);
    // On the face well above the wedge the bare cutter answers.
    p.build_up_thickness = 0;
    const geometry::PDCCutter<2> bare(p);
    log.check("build-up: none without thickness", bare.build_up() == nullptr);
    const Point<2> above = world<2>(-0.1, s_top + 2);
    log.check_below("build-up: above the wedge as the bare cutter",
                    std::abs(cutter.project(above).signed_distance -
                             bare.project(above).signed_distance),
                    1e-15);
    log.check_below("build-up: bare cutter's face distance there",
                    std::abs(bare.project(above).signed_distance - 0.1 * mm),
                    1e-12);
    // The wedge's front is a more negative rake face: D lies ahead of F.
    log.check("build-up: the wedge's front leans forward of the face",
              D[0] > F[0]);
    // A vanishing wedge moves no distance by more than its thickness.
    p.build_up_thickness = 1e-9 * mm;
    const geometry::PDCCutter<2> thin(p);
    log.check_below("build-up: a vanishing wedge leaves the distance",
                    std::abs(thin.project(front).signed_distance -
                             bare.project(front).signed_distance),
                    2e-9 * mm);
  }
} // namespace

namespace
{
  /**
   * A 4 x 2.2 mm block with 0.5 mm cells and a mesh line 0.77 mm deep: the
   * rows are 3 of 0.477 mm below the line and 2 of 0.385 mm above it.
   */
  void
  check_mesh_line_depth(rockcut_tests::Log &log)
  {
    geometry::RockSampleParameters p;
    p.length           = 4 * mm;
    p.height           = 2.2 * mm;
    p.coarse_cell_size = 0.5 * mm;
    p.mesh_line_depth  = 0.77 * mm;
    Triangulation<2> triangulation;
    geometry::make_coarse_sample(triangulation, p);
    std::set<long> rows;
    for (const auto &vertex : triangulation.get_vertices())
      rows.insert(std::lround(-vertex[1] / (1e-3 * mm)));
    const std::set<long> expected = {0, 385, 770, 1247, 1723, 2200};
    log.check("mesh line depth: row boundaries at 0, 0.385, 0.77, 1.247, "
              "1.723 and 2.2 mm below the surface",
              rows == expected);
    log.check("mesh line depth: 8 columns of 0.5 mm",
              triangulation.n_active_cells() == 8 * 5);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log               log;
  check_cutter<2>(log);
  check_cutter<3>(log);
  check_cutter_3d_off_plane(log);
  check_rounded_cutter<2>(log);
  check_rounded_cutter<3>(log);
  check_simple_obstacles(log);
  check_build_up(log);
  check_mesh_line_depth(log);
  return log.exit_code();
}
