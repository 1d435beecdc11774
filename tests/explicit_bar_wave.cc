// A 1D bar wave with the explicit engine: a 100 mm x 1 mm plane-strain
// strip of 400 x 4 square Q1 cells, every vertical displacement held (so
// the strain is uniaxial and the wave speed is the P-wave speed
// c = sqrt((K + 4G/3)/rho) = 4731 m/s of the elastic rock), starts at rest
// with a Gaussian velocity pulse (width 5 mm, 1 mm/s) at x = 30 mm, which
// splits into two pulses travelling at +-c. After the right-going pulse has
// run about 40 mm, its kinetic-energy centroid must have moved by c t
// within 1 %, and without damping (no bulk or mass damping) the energy
// (kinetic + internal) must equal the initial kinetic energy within 0.1 %.
#include <deal.II/base/mpi.h>

#include <rockcut/material/rock_material.h>

#include <cmath>

#include "rockcut_tests.h"

#include "explicit_test_model.h"

using namespace rockcut;
using namespace dealii;

namespace
{
  /** The centroid in x of the kinetic energy beyond @p from, and its sum. */
  std::pair<double, double>
  kinetic_centroid(const explicit_dynamics::ExplicitDynamics<2> &engine,
                   const std::vector<rockcut_tests::DofPoint>   &points,
                   const double                                  from)
  {
    const auto &v      = engine.velocity();
    const auto &m      = engine.nodal_mass();
    double      moment = 0, total = 0;
    for (unsigned int i = 0; i < points.size(); ++i)
      if (points[i].point[0] > from)
        {
          const double e =
            0.5 * m.local_element(i) * std::pow(v.local_element(i), 2);
          moment += e * points[i].point[0];
          total += e;
        }
    total = Utilities::MPI::sum(total, MPI_COMM_WORLD);
    return {Utilities::MPI::sum(moment, MPI_COMM_WORLD) / total, total};
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log               log;
  const RunParameters              p   = rockcut_tests::undamped_elastic_rock();
  const material::RockLaw          law = material::make_rock_law(p.material);
  auto                             model = rockcut_tests::make_block(
    MPI_COMM_WORLD, 0.1, 1e-3, 400, 4, rockcut_tests::hold_vertical);
  auto engine = rockcut_tests::make_engine(*model, law, p);

  const double x0 = 0.03, width = 5e-3, speed = 1e-3;
  const auto   points =
    rockcut_tests::owned_dof_points(*model, engine->dof_layout());
  for (unsigned int i = 0; i < points.size(); ++i)
    if (points[i].component == 0)
      engine->velocity().local_element(i) =
        speed * std::exp(-std::pow((points[i].point[0] - x0) / width, 2));
  engine->initialize();
  const double K       = law.elasticity().bulk_modulus();
  const double G       = law.elasticity().shear_modulus();
  const double c       = std::sqrt((K + 4 * G / 3) / p.material.density);
  const double initial = engine->energies().kinetic;

  while (engine->time() < 0.04 / c)
    engine->step();
  const auto right = kinetic_centroid(*engine, points, x0);
  // The right-going half of the pulse is centred at x0 + c t.
  const double measured = (right.first - x0) / engine->time();
  log.line("P-wave speed " + rockcut_tests::rounded(c) + " m/s, measured " +
           rockcut_tests::rounded(measured) + " m/s");
  log.check_relative("pulse travels at the P-wave speed (1 %)",
                     measured,
                     c,
                     0.01);
  log.check_relative(
    "the right-going pulse carries a quarter of the energy as kinetic",
    right.second / initial,
    0.25,
    0.05);
  const auto   e     = engine->energies();
  const double total = e.kinetic + e.internal();
  log.check_relative("energy conserved without damping (0.1 %)",
                     total,
                     initial,
                     1e-3);
  log.check_below("no energy dissipated by viscosity",
                  e.viscous + e.damping,
                  1e-12 * initial);
  return log.exit_code();
}
