// The contact law of the crushed particles (CrushedParticles), on one disc
// of radius 0.1 mm and mass 1e-3 kg/m against a rigid cylinder (R 1 mm)
// and against the faces of a 1 x 0.5 mm block of 0.25 mm Q1 cells, with
// the springs' stiffness set for a 0.1 us step and the motion integrated
// with steps 50 times shorter (the law, not the time discretisation, is
// tested). Checks:
//  - an elastic head-on impact (no dashpot, no friction) returns the
//    speed (1e-3) and books no dissipation;
//  - with the dashpot at 0.3 of critical the restitution is the one of an
//    independent RK4 integration of m x'' = -max(0, k x + c x') (0.5 %),
//    and the kinetic energy lost is the dissipation booked (1e-3);
//  - an oblique impact that slides throughout (at 10 times the approach
//    speed, so that the stick spring's loading at first touch is a small
//    part of the contact) changes the tangential velocity by mu times the
//    normal change (Coulomb's impulse, 1 %), and the kinetic energy it
//    loses is the dashpot's and the slip's dissipation booked (1e-3);
//  - a disc pressed delta into the inside of a face gets k delta along
//    the face's normal, with k = f m/dt^2 (f = 1/8), the smaller of the two
//    masses, and its nodes get the reaction, half each (1e-12);
//  - a disc pressed delta onto the block's corner gets k delta once, along
//    the diagonal, not once per face (1e-12).
#include <deal.II/base/mpi.h>

#include <rockcut/explicit/crushed_particles.h>
#include <rockcut/geometry/obstacle_setup.h>

#include <cmath>

#include "explicit_test_model.h"

using namespace rockcut;
using namespace dealii;
using Particles = explicit_dynamics::CrushedParticles<2>;
using explicit_dynamics::VectorType;

namespace
{
  constexpr double mass   = 1e-3;
  constexpr double radius = 1e-4;
  constexpr double dt_k   = 1e-7;
  constexpr double f      = 0.125;


  /** The contact values with damping ratio @p zeta and friction @p mu. */
  explicit_dynamics::ParticleContactParameters
  law(const double zeta, const double mu)
  {
    explicit_dynamics::ParticleContactParameters c;
    c.stiffness       = f;
    c.damping_ratio   = zeta;
    c.cutter_friction = mu;
    c.rock_friction   = mu;
    return c;
  }

  /** What an impact on the cylinder gave. */
  struct Impact
  {
    Tensor<1, 2> v_in, v_out, normal;
    double       dissipated = 0;
  };

  /**
   * A disc that meets the cylinder at rest with velocity
   * @p approach (along -n) + @p slide (along the tangent), integrated with
   * dt_k/50 until it has left.
   */
  Impact
  impact(const double zeta,
         const double mu,
         const double approach,
         const double slide)
  {
    auto model = rockcut_tests::make_block(
      MPI_COMM_WORLD, 1e-3, 5e-4, 4, 2, [](const auto &, auto &) {});
    explicit_dynamics::DofLayout<2> layout(*model);
    Particles particles(*model, layout, {}, BoundingBox<2>(), law(zeta, mu));
    auto      obstacle = rockcut_tests::cylinder_obstacle();
    // Put the cylinder 0.001 r from the disc's surface (the disc slides
    // little along it before it meets it), then start the disc.
    Particles::Particle p;
    p.x            = Point<2>(-5e-3, 5e-3);
    p.mass         = mass;
    p.radius       = radius;
    const auto hit = obstacle->project(p.x);
    obstacle->set_translation(obstacle->translation() +
                              (hit.signed_distance - 1.001 * radius) *
                                hit.normal);
    Impact result;
    result.normal = hit.normal;
    Tensor<1, 2> tangent;
    tangent[0]  = -hit.normal[1];
    tangent[1]  = hit.normal[0];
    p.v         = -approach * hit.normal + slide * tangent;
    result.v_in = p.v;
    particles.insert(p);
    VectorType u, v, force, dissipative;
    for (VectorType *x : {&u, &v, &force, &dissipative})
      layout.reinit(*x);
    const double dt      = dt_k / 50;
    bool         touched = false;
    double       deepest = radius;
    for (unsigned int n = 0; n < 200000; ++n)
      {
        const auto totals = particles.apply(
          u, v, *obstacle, Tensor<1, 2>(), dt_k, dt, force, dissipative);
        // The normal at the deepest point of the contact (it turns as the
        // disc slides along the cylinder).
        const auto now = obstacle->project(particles.state()[0].x);
        if (now.signed_distance < deepest)
          {
            deepest       = now.signed_distance;
            result.normal = now.normal;
          }
        touched |= totals.n_cutter_contacts > 0;
        result.dissipated += totals.slip_dissipation;
        if (touched && totals.n_cutter_contacts == 0)
          break;
        result.dissipated -= particles.advance(dt, dt);
      }
    result.v_out = particles.state()[0].v;
    return result;
  }

  /**
   * The restitution of m x'' = -max(0, k x + c x') from x = 0, x' = 1
   * (RK4, 1e5 steps over the contact), an independent value.
   */
  double
  restitution(const double zeta)
  {
    const double k = 2 * f * mass / (dt_k * dt_k);
    const double c = 2 * zeta * std::sqrt(k * mass);
    const auto   a = [&](const double x, const double y) {
      return -std::max(0.0, k * x + c * y) / mass;
    };
    const double h = M_PI * std::sqrt(mass / k) / 1e5;
    double       x = 0, y = 1;
    for (unsigned int n = 0; n < 10000000; ++n)
      {
        const double k1x = y, k1y = a(x, y);
        const double k2x = y + 0.5 * h * k1y,
                     k2y = a(x + 0.5 * h * k1x, y + 0.5 * h * k1y);
        const double k3x = y + 0.5 * h * k2y,
                     k3y = a(x + 0.5 * h * k2x, y + 0.5 * h * k2y);
        const double k4x = y + h * k3y, k4y = a(x + h * k3x, y + h * k3y);
        const double x_new = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
        const double y_new = y + h / 6 * (k1y + 2 * k2y + 2 * k3y + k4y);
        if (x_new <= 0 && n > 0)
          return -y_new;
        x = x_new;
        y = y_new;
      }
    return std::numeric_limits<double>::quiet_NaN();
  }

  /** The force on a disc at @p centre on the block, and on its nodes. */
  struct FaceForces
  {
    Tensor<1, 2> on_disc, on_nodes;
    unsigned int loaded_nodes = 0;
    double       largest_node = 0;
  };

  FaceForces
  on_block(const Point<2> &centre)
  {
    auto model = rockcut_tests::make_block(
      MPI_COMM_WORLD, 1e-3, 5e-4, 4, 2, [](const auto &, auto &) {});
    explicit_dynamics::DofLayout<2> layout(*model);
    // Right (1) and top (3) faces are exposed.
    BoundingBox<2> box({Point<2>(0, 0), Point<2>(1e-3, 5e-4)});
    Particles      particles(*model, layout, {1, 3}, box, law(0, 0));
    VectorType     u, v, nodal_mass, force, dissipative;
    for (VectorType *x : {&u, &v, &nodal_mass, &force, &dissipative})
      layout.reinit(*x);
    // Nodes of twice the disc's mass: the disc's mass sets k.
    nodal_mass = 2 * mass;
    particles.rebuild(nodal_mass);
    Particles::Particle p;
    p.x      = centre;
    p.mass   = mass;
    p.radius = radius;
    particles.insert(p);
    auto         obstacle = rockcut_tests::cylinder_obstacle();
    Tensor<1, 2> far;
    far[1] = 1;
    obstacle->set_translation(far);
    particles.apply(
      u, v, *obstacle, Tensor<1, 2>(), dt_k, 0.0, force, dissipative);
    force.compress(VectorOperation::add);
    FaceForces f;
    f.on_disc = particles.state()[0].force;
    for (unsigned int i = 0; i < force.locally_owned_size(); ++i)
      if (force.local_element(i) != 0)
        {
          ++f.loaded_nodes;
          f.largest_node =
            std::max(f.largest_node, std::abs(force.local_element(i)));
        }
    const std::vector<rockcut_tests::DofPoint> points =
      rockcut_tests::owned_dof_points(*model, layout);
    for (unsigned int i = 0; i < points.size(); ++i)
      f.on_nodes[points[i].component] += force.local_element(i);
    return f;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log                       log;

  const Impact elastic = impact(0, 0, 1, 0);
  log.check_relative("elastic impact returns the speed (1e-3)",
                     elastic.v_out * elastic.normal,
                     1.0,
                     1e-3);
  log.check("elastic impact dissipates nothing",
            std::abs(elastic.dissipated) < 1e-9 * 0.5 * mass);

  const Impact damped = impact(0.3, 0, 1, 0);
  const double e      = damped.v_out * damped.normal;
  log.check_relative("restitution at 0.3 of critical = RK4 (0.5 %)",
                     e,
                     restitution(0.3),
                     5e-3);
  log.check_relative("kinetic energy lost = dissipation booked (1e-3)",
                     damped.dissipated,
                     0.5 * mass * (1 - e * e),
                     1e-3);

  const double       mu      = 0.3;
  const Impact       oblique = impact(0.3, mu, 1, 10);
  const Tensor<1, 2> change  = oblique.v_out - oblique.v_in;
  const double       normal  = change * oblique.normal;
  const double       sliding = (change - normal * oblique.normal).norm();
  log.check_relative("sliding impact: tangential change = mu x normal (1 %)",
                     sliding / normal,
                     mu,
                     1e-2);
  log.check_relative(
    "sliding impact: kinetic energy lost = dissipation booked (1e-3)",
    oblique.dissipated,
    0.5 * mass * (oblique.v_in.norm_square() - oblique.v_out.norm_square()),
    1e-3);

  const double delta = 1e-3 * radius;
  const double k     = f * mass / (dt_k * dt_k);
  // Over the middle of the second top face, and over the top right corner.
  const FaceForces face = on_block(Point<2>(3.75e-4, 5e-4 + radius - delta));
  log.check_relative("face: the disc gets k delta upwards (1e-12)",
                     face.on_disc[1],
                     k * delta,
                     1e-12);
  log.check("face: the two nodes get the reaction, half each (1e-12)",
            face.loaded_nodes == 2 &&
              std::abs(face.largest_node - 0.5 * k * delta) <
                1e-12 * k * delta &&
              (face.on_nodes + face.on_disc).norm() < 1e-12 * k * delta &&
              std::abs(face.on_disc[0]) < 1e-12 * k * delta);
  const Point<2> corner(1e-3, 5e-4);
  Tensor<1, 2>   diagonal;
  diagonal[0] = diagonal[1] = M_SQRT1_2;
  const FaceForces vertex   = on_block(corner + (radius - delta) * diagonal);
  log.check_relative("corner: the disc gets k delta once (1e-12)",
                     vertex.on_disc.norm(),
                     k * delta,
                     1e-12);
  log.check("corner: along the diagonal, reaction on the corner node",
            vertex.loaded_nodes == 2 &&
              std::abs(vertex.on_disc[0] - vertex.on_disc[1]) <
                1e-12 * k * delta &&
              (vertex.on_nodes + vertex.on_disc).norm() < 1e-12 * k * delta);
  return log.exit_code();
}
