// Local non-viscous damping (Cundall 1987; FLAC, PFC) in the explicit
// engine, on a 100 mm x 1 mm plane-strain bar of 200 x 2 Q1 cells with
// every vertical displacement held, free at both ends, without bulk
// viscosity:
// - The first free-free mode (velocity V cos(pi x/L), started at rest in
//   its equilibrium shape) behaves as one oscillator whose force is
//   (1 + beta) k u while it decelerates and (1 - beta) k u while it
//   accelerates: from one kinetic-energy peak to the next (half a cycle)
//   the energy falls by (1 - beta)/(1 + beta). Checked within 2 % at
//   beta = 0.5 (the discrete mode is not exactly the cosine).
// - The energy balance closes with the damping work: kinetic + internal +
//   damping equals the initial kinetic energy within 1e-3.
// - The stable step is 1/sqrt(1 + beta) of the undamped one.
// - A rigid translation (no net force) keeps its velocity and does no
//   damping work (1e-6, the round-off of the internal forces of a moving
//   mesh): the damping acts on accelerations, not on steady
//   motion, unlike mass-proportional damping, which slows it at the rate
//   alpha (checked against exp(-alpha t) within 1e-3).
#include <deal.II/base/mpi.h>

#include <rockcut/material/rock_material.h>

#include <cmath>

#include "rockcut_tests.h"

#include "explicit_test_model.h"

using namespace rockcut;
using namespace dealii;

namespace
{
  const double length = 0.1;

  /**
   * The elastic bar on the explicit engine, with the entries @p damping
   * added to 'Solver/Explicit'.
   */
  struct Bar
  {
    Bar(const std::string &damping)
      : p(rockcut_tests::elastic_rock_parameters(R"(
subsection Solver
  subsection Explicit
    set Linear bulk viscosity    = 0
    set Quadratic bulk viscosity = 0
)" + damping + R"(
  end
end
)"))
      , law(material::make_rock_law(p.material))
      , model(rockcut_tests::make_block(MPI_COMM_WORLD,
                                        length,
                                        1e-3,
                                        200,
                                        2,
                                        rockcut_tests::hold_vertical))
      , engine(rockcut_tests::make_engine(*model, law, p))
      , points(rockcut_tests::owned_dof_points(*model, engine->dof_layout()))
    {}

    /** Start with the horizontal velocity @p shape(x), then initialise. */
    template <typename Shape>
    void
    start(const Shape &shape)
    {
      for (unsigned int i = 0; i < points.size(); ++i)
        if (points[i].component == 0)
          engine->velocity().local_element(i) = shape(points[i].point[0]);
      engine->initialize();
    }

    RunParameters                                           p;
    material::RockLaw                                       law;
    std::unique_ptr<solver::FEModel<2>>                     model;
    std::unique_ptr<explicit_dynamics::ExplicitDynamics<2>> engine;
    std::vector<rockcut_tests::DofPoint>                    points;
  };

  const auto first_mode = [](const double x) {
    return 1e-3 * std::cos(numbers::PI * x / length);
  };

  /** The ratio of the second kinetic-energy peak to the first. */
  void
  check_mode_decay(rockcut_tests::Log &log, const double beta)
  {
    Bar bar("    set Local damping = " + std::to_string(beta) + "\n");
    bar.start(first_mode);
    const double initial = bar.engine->energies().kinetic;
    // Past the first minimum of the kinetic energy, find its next peak.
    double previous = initial, peak = 0;
    bool   past_minimum = false;
    while (bar.engine->time() < 4 * length / 4700)
      {
        bar.engine->step();
        const double kinetic = bar.engine->energies().kinetic;
        if (!past_minimum && kinetic > previous && kinetic < 0.5 * initial)
          past_minimum = true;
        if (past_minimum && kinetic < previous)
          break;
        peak     = kinetic;
        previous = kinetic;
      }
    log.check_relative("half a cycle of the first mode keeps (1 - beta)/(1 + "
                       "beta) of its energy (2 %)",
                       peak / initial,
                       (1 - beta) / (1 + beta),
                       0.02);
    const auto e = bar.engine->energies();
    log.check_relative("kinetic + internal + damping work = initial energy "
                       "(1e-3)",
                       e.kinetic + e.internal() + e.damping,
                       initial,
                       1e-3);
  }

  /** The stable step with local damping against the undamped one. */
  void
  check_time_step(rockcut_tests::Log &log, const double beta)
  {
    Bar damped("    set Local damping = " + std::to_string(beta) + "\n");
    Bar undamped("");
    damped.start(first_mode);
    undamped.start(first_mode);
    log.check_relative("the stable step shrinks by 1/sqrt(1 + beta)",
                       damped.engine->time_step(),
                       undamped.engine->time_step() / std::sqrt(1 + beta),
                       1e-12);
  }

  /** A rigid translation under local and under mass damping. */
  void
  check_translation(rockcut_tests::Log &log)
  {
    const double speed = 1.0, alpha = 3e3;
    Bar          local("    set Local damping = 0.8\n");
    Bar mass("    set Mass damping = " + std::to_string(alpha) + " 1/s\n");
    local.start([&](double) { return speed; });
    mass.start([&](double) { return speed; });
    for (unsigned int n = 0; n < 2000; ++n)
      {
        local.engine->step();
        mass.engine->step();
      }
    const double v_local = local.engine->velocity().linfty_norm();
    const double v_mass  = mass.engine->velocity().linfty_norm();
    log.check_relative("a rigid translation keeps its speed under local "
                       "damping",
                       v_local,
                       speed,
                       1e-6);
    log.check_below("and does no damping work",
                    std::abs(local.engine->energies().damping),
                    1e-6 * local.engine->energies().kinetic);
    log.check_relative("mass damping slows it as exp(-alpha t) (1e-3)",
                       v_mass,
                       speed * std::exp(-alpha * mass.engine->time()),
                       1e-3);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log               log;
  check_mode_decay(log, 0.5);
  check_time_step(log, 0.5);
  check_translation(log);
  return log.exit_code();
}
