// The crushed layer's options of CrushedParticles: the discs' area
// (ParticleContactParameters::area_fraction) and the seals under the mud
// pressure (ParticleContactParameters::mud_pressure), on one
// disc of radius 0.1 mm and mass 1e-3 kg/m on the top face of a 1 x 0.5 mm
// block of 0.25 mm Q1 cells, and on a pair of discs, at p = 20.7 MPa, with
// the springs' stiffness k = f m/dt^2 set for a 0.1 us step. Checks:
//  - a disc at the overlap p w/k (w = 2 r) is at rest: the seal's pull
//    p w balances its spring (1e-12), and the face's nodes get no net force,
//    so that the rock keeps its own pressure load (1e-12);
//  - below half that overlap the seal is 2 k delta: the disc is pulled in
//    by k delta (1e-9: the overlap is a difference of positions);
//  - the force on a disc pressed into the face is the derivative of the
//    energy booked (springs and seal), by central differences over the
//    overlap (1e-6), and the seal's part is the closed form (1e-12);
//  - two discs carry equal and opposite forces along their line, with the
//    seal of width 2 r/sqrt(3) (1e-12);
//  - a disc that slides along the face at its rest overlap decelerates at
//    mu p w/m (Coulomb on the normal force that the mud pressure gives it,
//    1 %); without the mud pressure it keeps its speed (1e-9), and with
//    the option off the pressure is ignored (1e-9);
//  - a cell's disc has the area fraction of the cell's area (1e-12), or
//    with the fraction 0 the cell's inscribed disc (pi/4 of a square);
//  - a fresh disc's contact starts unloaded at its overlap, loads with
//    k times the overlap beyond it (1e-9), and its rest overlap falls with
//    the overlap: pressed in again from there, it loads from there (1e-9).
//  - a disc that has gone 0.05 mm through the top face into a cell, when
//    the cell is removed: the face the removal exposes under it (its left
//    neighbour's side face, 0.05 mm from its centre) meets it unloaded,
//    with no spring energy at either of the removal's evaluations, and
//    pushed further in it loads with k times the push (1e-9); before the
//    removal its spring held 0.5 k delta^2 (1e-9).
#include <deal.II/base/mpi.h>

#include <rockcut/explicit/crushed_particles.h>
#include <rockcut/geometry/obstacle_setup.h>

#include <array>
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
  constexpr double p_mud  = 20.7e6;
  constexpr double mu     = 0.6;
  /** The sliding disc's starting speed, m/s. */
  constexpr double v_slide = 20;
  /** The top face's y, m. */
  constexpr double top = 5e-4;

  /** A 1 mm cylinder obstacle far above the block. */
  std::unique_ptr<geometry::Obstacle<2>>
  far_cylinder()
  {
    auto         obstacle = rockcut_tests::cylinder_obstacle();
    Tensor<1, 2> far;
    far[1] = 1;
    obstacle->set_translation(far);
    return obstacle;
  }

  /** The contact law, with the seals on or off, and the area fraction. */
  explicit_dynamics::ParticleContactParameters
  law(const bool seals, const double zeta, const double area_fraction = 0)
  {
    explicit_dynamics::ParticleContactParameters c;
    c.area_fraction   = area_fraction;
    c.stiffness       = f;
    c.damping_ratio   = zeta;
    c.cutter_friction = mu;
    c.rock_friction   = mu;
    c.mud_pressure    = seals;
    return c;
  }

  /** The block, its layout, vectors and the particles on its top face. */
  struct Block
  {
    std::unique_ptr<solver::FEModel<2>>              model;
    std::unique_ptr<explicit_dynamics::DofLayout<2>> layout;
    std::unique_ptr<Particles>                       particles;
    VectorType                                       u, v, force, dissipative;
    std::unique_ptr<geometry::Obstacle<2>>           obstacle = far_cylinder();

    Block(const bool   seals,
          const double zeta,
          const double pressure,
          const double area_fraction = 0)
      : model(rockcut_tests::make_block(MPI_COMM_WORLD,
                                        1e-3,
                                        top,
                                        4,
                                        2,
                                        [](const auto &, auto &) {}))
      , layout(std::make_unique<explicit_dynamics::DofLayout<2>>(*model))
    {
      // The top face (3) is exposed.
      const BoundingBox<2> box({Point<2>(0, 0), Point<2>(1e-3, top)});
      particles = std::make_unique<Particles>(*model,
                                              *layout,
                                              std::set<types::boundary_id>{3},
                                              box,
                                              law(seals, zeta, area_fraction));
      for (VectorType *x : {&u, &v, &force, &dissipative})
        layout->reinit(*x);
      rebuild();
      particles->set_mud_pressure(pressure);
    }

    /** Collect the exposed faces (after a change of the eroded flags). */
    void
    rebuild()
    {
      VectorType nodal_mass;
      layout->reinit(nodal_mass);
      // Nodes of twice the disc's mass: the disc's mass sets k.
      nodal_mass = 2 * mass;
      particles->rebuild(nodal_mass);
    }

    /** One evaluation over the step @p dt (0: static). */
    explicit_dynamics::ParticleTotals<2>
    evaluate(const double dt)
    {
      force             = 0;
      dissipative       = 0;
      const auto totals = particles->apply(
        u, v, *obstacle, Tensor<1, 2>(), dt_k, dt, force, dissipative);
      force.compress(VectorOperation::add);
      return totals;
    }

    /** The sum of the node forces. */
    Tensor<1, 2>
    node_force() const
    {
      Tensor<1, 2>                               sum;
      const std::vector<rockcut_tests::DofPoint> points =
        rockcut_tests::owned_dof_points(*model, *layout);
      for (unsigned int i = 0; i < points.size(); ++i)
        sum[points[i].component] += force.local_element(i);
      return sum;
    }
  };

  /** A disc at height y of its centre over x = 0.375 mm. */
  Particles::Particle
  disc(const double x, const double y)
  {
    Particles::Particle p;
    p.x      = Point<2>(x, y);
    p.mass   = mass;
    p.radius = radius;
    return p;
  }

  /**
   * The radius of the disc that CrushedParticles makes of the block's first
   * cell (0.25 mm square) with the area fraction @p fraction, and the area
   * fraction it reports.
   */
  std::pair<double, double>
  cell_disc(const double fraction)
  {
    Block block(false, 0, 0, fraction);
    block.particles->create(
      block.layout->cells()[0], mass, block.u, block.v, *block.obstacle);
    block.particles->add_created();
    return {block.particles->state()[0].radius,
            block.particles->area_fraction()};
  }

  /**
   * The normal force on a fresh disc that met the top face at the overlap
   * @p start and then has the overlaps @p path, one evaluation each.
   */
  std::vector<double>
  fresh_path(const double start, const std::vector<double> &path)
  {
    Block               block(false, 0, 0);
    Particles::Particle p = disc(3.75e-4, top + radius - start);
    p.fresh               = true;
    block.particles->insert(p);
    std::vector<double> forces{block.evaluate(0).spring_energy};
    for (const double delta : path)
      {
        // Move the disc to the overlap (a re-insertion keeps no history).
        block.particles->set_position(0,
                                      Point<2>(3.75e-4, top + radius - delta));
        block.evaluate(0);
        forces.push_back(block.particles->state()[0].force[1]);
      }
    return forces;
  }

  /**
   * A disc 0.05 mm inside the top row's second cell, right of its left
   * face, before and after that cell is removed: its spring energy before,
   * the spring energy of the removal's two evaluations, the disc's x force
   * then, and that force once it is pushed @p d further left.
   */
  std::array<double, 5>
  exposed_face(const double d)
  {
    Block block(false, 0, 0);
    block.particles->insert(disc(3.0e-4, 4.5e-4));
    const double before = block.evaluate(0).spring_energy;
    for (const auto &cell : block.layout->cells())
      if (cell->center().distance(Point<2>(3.75e-4, 3.75e-4)) < 1e-9)
        block.model->eroded[cell->active_cell_index()] = 1;
    block.rebuild();
    const double first  = block.evaluate(0).spring_energy;
    const double second = block.evaluate(0).spring_energy;
    const double force  = block.particles->state()[0].force[0];
    block.particles->set_position(0, Point<2>(3.0e-4 - d, 4.5e-4));
    block.evaluate(0);
    return {before, first, second, force, block.particles->state()[0].force[0]};
  }

  /** The force on a disc pressed delta into the top face, and its energy. */
  std::pair<Tensor<1, 2>, explicit_dynamics::ParticleTotals<2>>
  pressed(const double delta, const bool seals = true)
  {
    Block block(seals, 0, p_mud);
    block.particles->insert(disc(3.75e-4, top + radius - delta));
    const auto totals = block.evaluate(0);
    return {block.particles->state()[0].force, totals};
  }

  /**
   * The speed of a disc that slides along the face at the overlap
   * @p delta with the mud pressure @p pressure, from 20 m/s, after 1000
   * steps of dt_k/50 (the stick spring has long since slipped) and after
   * twice that.
   */
  std::pair<double, double>
  slide(const double pressure, const double delta)
  {
    Block               block(true, 0.3, pressure);
    Particles::Particle p = disc(3.0e-4, top + radius - delta);
    p.v[0]                = v_slide;
    block.particles->insert(p);
    const double dt = dt_k / 50;
    double       v1 = 0;
    for (unsigned int n = 0; n < 2000; ++n)
      {
        if (n == 1000)
          v1 = block.particles->state()[0].v[0];
        block.evaluate(dt);
        block.particles->advance(dt, dt);
      }
    return {v1, block.particles->state()[0].v[0]};
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log                       log;

  const double k     = f * mass / (dt_k * dt_k);
  const double w     = 2 * radius;
  const double rest  = p_mud * w / k;
  const double scale = p_mud * w;

  {
    Block block(true, 0, p_mud);
    block.particles->insert(disc(3.75e-4, top + radius - rest));
    block.evaluate(0);
    const Tensor<1, 2> on_disc = block.particles->state()[0].force;
    log.check("rest overlap p w/k: the seal balances the spring (1e-12)",
              on_disc.norm() < 1e-12 * scale);
    log.check("rest overlap: the face's nodes get no net force (1e-12)",
              block.node_force().norm() < 1e-12 * scale);
  }
  {
    const double delta = 0.2 * rest;
    log.check_relative(
      "below half the rest overlap: pulled in by k delta (1e-9)",
      -pressed(delta).first[1],
      k * delta,
      1e-9);
  }
  {
    // The energy is a potential of the force: -dE/d(delta) along the
    // normal is minus the force on the disc (the overlap grows downwards).
    bool         conservative = true, closed_form = true;
    const double h = 1e-4 * rest;
    for (const double delta : {0.1 * rest, 0.4 * rest, 0.8 * rest, 1.5 * rest})
      {
        const auto [force, totals] = pressed(delta);
        const double dE            = (pressed(delta + h).second.spring_energy -
                           pressed(delta - h).second.spring_energy) /
                          (2 * h);
        conservative &= std::abs(dE - force[1]) < 1e-6 * scale;
        const double reach = 0.5 * rest;
        const double seal  = delta <= reach ?
                               -k * delta * delta :
                               -k * reach * reach - scale * (delta - reach);
        closed_form &=
          std::abs(totals.seal_energy - seal) < 1e-12 * scale * rest;
      }
    log.check("force = derivative of the booked energy (1e-6)", conservative);
    log.check("seal energy = closed form (1e-12)", closed_form);
  }
  {
    Block        block(true, 0, p_mud);
    const double w_pair = 2 * radius / std::sqrt(3.0);
    const double delta  = 2 * p_mud * w_pair / k;
    block.particles->insert(disc(3.0e-4, 8e-4));
    block.particles->insert(disc(3.0e-4 + 2 * radius - delta, 8e-4));
    block.evaluate(0);
    const auto  &s = block.particles->state();
    Tensor<1, 2> expected;
    expected[0] = -(k * delta - p_mud * w_pair);
    log.check("pair: equal and opposite, with the seal 2 r/sqrt(3) (1e-12)",
              (s[0].force - expected).norm() < 1e-12 * scale &&
                (s[0].force + s[1].force).norm() < 1e-12 * scale);
  }
  {
    // Slip is what the pressure resists: mu p w/m.
    const auto   with    = slide(p_mud, rest);
    const double t       = 1000 * dt_k / 50;
    const double decel   = (with.first - with.second) / t;
    const auto   without = slide(0, 0.0);
    log.check_relative("sliding at the rest overlap: deceleration mu p w/m",
                       decel,
                       mu * p_mud * w / mass,
                       1e-2);
    log.check("without the mud pressure the disc keeps its speed (1e-9)",
              std::abs(without.second - v_slide) < 1e-9 * v_slide);
  }
  {
    const double delta = 0.5 * rest;
    log.check_relative("option off: the pressure is ignored (k delta, 1e-9)",
                       pressed(delta, false).first[1],
                       k * delta,
                       1e-9);
  }
  {
    const double cell_area      = 2.5e-4 * 2.5e-4;
    const auto [r_fraction, af] = cell_disc(0.82);
    log.check_relative("disc of a cell: pi r^2 = 0.82 of the cell's area",
                       M_PI * r_fraction * r_fraction,
                       0.82 * cell_area,
                       1e-12);
    log.check_relative("disc of a cell: the area fraction reported",
                       af,
                       0.82,
                       1e-12);
    const auto [r_inscribed, af0] = cell_disc(0);
    log.check_relative("fraction 0: the inscribed disc, pi/4 of the square",
                       af0,
                       M_PI / 4,
                       1e-12);
    log.check_relative("fraction 0: radius half the side",
                       r_inscribed,
                       1.25e-4,
                       1e-12);
  }
  {
    const double              start = 0.2 * radius, d = 1e-3 * radius;
    const std::vector<double> forces =
      fresh_path(start, {start, start + d, 0.5 * start, 0.5 * start + d});
    log.check("fresh contact: no energy at its first overlap",
              std::abs(forces[0]) < 1e-30);
    log.check("fresh contact: unloaded at its first overlap",
              std::abs(forces[1]) < 1e-9 * k * d);
    log.check_relative("fresh contact: k times the overlap beyond it (1e-9)",
                       forces[2],
                       k * d,
                       1e-9);
    log.check("fresh contact: unloaded at a smaller overlap",
              std::abs(forces[3]) < 1e-9 * k * d);
    log.check_relative("fresh contact: loads from the lowered rest (1e-9)",
                       forces[4],
                       k * d,
                       1e-9);
  }
  {
    const double d       = 1e-3 * radius;
    const auto   exposed = exposed_face(d);
    log.check_relative("through a face: its spring holds 0.5 k delta^2",
                       exposed[0],
                       0.5 * k * 5e-5 * 5e-5,
                       1e-9);
    log.check("removal under a disc: no energy from the exposed face",
              std::abs(exposed[1]) < 1e-30 && std::abs(exposed[2]) < 1e-30);
    log.check("removal under a disc: the exposed face is unloaded",
              std::abs(exposed[3]) < 1e-9 * k * d);
    log.check_relative("exposed face: k times the push beyond it (1e-9)",
                       exposed[4],
                       k * d,
                       1e-9);
  }
  return log.exit_code();
}
