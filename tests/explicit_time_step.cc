// The stable time step of the explicit engine (elastic rock, no damping).
//  - On a 4 mm x 4 mm block of 16 x 16 square Q1 cells with a fixed base,
//    the engine's cell limit 2/omega_e (power iteration on each cell's
//    lumped mass and stiffness) equals 2/sqrt(lambda_max) of the element
//    matrices computed independently here with LAPACK (1e-6), and a run
//    at 0.9 times it stays bounded. (There the element bound is below the
//    mesh's limit: its highest element mode, uniform dilation, cannot
//    occur in every cell at once.)
//  - On a free 20 mm x 0.25 mm bar of 80 x 1 cells whose vertical
//    displacements are held (uniaxial strain), the supported components
//    are left out of the cell iteration: the limit is the closed form
//    h/c of a 1D bar (1e-6) and the mesh's own limit (the alternating
//    mode reaches it exactly). From a small random velocity field a run
//    at 1.05 times the computed limit blows up and the engine stops it
//    with its Instability error within 3000 steps; a run at 0.9 times it
//    keeps its energy within 0.1 % over 3000 steps.
#include <deal.II/base/mpi.h>

#include <deal.II/fe/fe_values.h>

#include <deal.II/lac/lapack_full_matrix.h>

#include <rockcut/material/rock_material.h>
#include <rockcut/solver/boundary_conditions.h>

#include <cmath>

#include "rockcut_tests.h"

#include "explicit_test_model.h"

using namespace rockcut;
using namespace dealii;

namespace
{
  /** Fix the base (boundary id 2). */
  void
  fix_base(const DoFHandler<2>       &dof_handler,
           AffineConstraints<double> &constraints)
  {
    solver::BoundaryParameters base;
    solver::add_support_constraints(dof_handler, base, constraints);
  }

  /**
   * The largest eigenvalue of M^-1 K for the first owned cell of @p model
   * (elastic plane-strain stiffness, row-sum lumped mass, no supports),
   * with LAPACK.
   */
  double
  element_eigenvalue(const solver::FEModel<2> &model,
                     const material::RockLaw  &law,
                     const double              density)
  {
    FEValues<2> values(model.mapping,
                       model.fe,
                       model.quadrature,
                       update_values | update_gradients | update_JxW_values);
    values.reinit(model.dof_handler.begin_active());
    const unsigned int               n = model.fe.n_dofs_per_cell();
    const FEValuesExtractors::Vector u(0);
    const SymmetricTensor<4, 2>      C =
      material::in_plane_part<2>(law.elasticity().stiffness());
    LAPACKFullMatrix<double> A(n, n);
    std::vector<double>      m(n, 0.0);
    for (unsigned int q = 0; q < values.n_quadrature_points; ++q)
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int j = 0; j < n; ++j)
          {
            A(i, j) += values[u].symmetric_gradient(i, q) * C *
                       values[u].symmetric_gradient(j, q) * values.JxW(q);
            m[i] += density * values[u].value(i, q) * values[u].value(j, q) *
                    values.JxW(q);
          }
    for (unsigned int i = 0; i < n; ++i)
      for (unsigned int j = 0; j < n; ++j)
        A(i, j) /= std::sqrt(m[i] * m[j]);
    A.compute_eigenvalues();
    double largest = 0;
    for (unsigned int i = 0; i < n; ++i)
      largest = std::max(largest, A.eigenvalue(i).real());
    return largest;
  }

  /** What a run at a multiple of the computed limit gave. */
  struct Outcome
  {
    bool        stopped = false;
    std::string message;
    double      energy_ratio = 0;
    double      limit        = 0;
  };

  /**
   * Run 3000 steps on @p model at @p factor times the computed limit from
   * a small random velocity field.
   */
  Outcome
  run(solver::FEModel<2> &model, const double factor)
  {
    RunParameters p                 = rockcut_tests::undamped_elastic_rock();
    p.explicit_solver.safety_factor = factor;
    const material::RockLaw law     = material::make_rock_law(p.material);
    auto                    engine  = rockcut_tests::make_engine(model, law, p);
    auto                   &v       = engine->velocity();
    for (unsigned int i = 0; i < v.locally_owned_size(); ++i)
      v.local_element(i) = 1e-3 * std::sin(12.9898 * i + 78.233 * (i % 7));
    engine->initialize();
    Outcome outcome;
    outcome.limit        = engine->stable_time_step();
    const double initial = engine->energies().kinetic;
    try
      {
        for (unsigned int k = 0; k < 3000; ++k)
          engine->step();
      }
    catch (const explicit_dynamics::Instability &error)
      {
        outcome.stopped = true;
        outcome.message = error.what();
        return outcome;
      }
    const auto e         = engine->energies();
    outcome.energy_ratio = (e.kinetic + e.internal()) / initial;
    return outcome;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log               log;
  const RunParameters              p = rockcut_tests::elastic_rock_parameters();
  const material::RockLaw          law = material::make_rock_law(p.material);
  {
    auto block =
      rockcut_tests::make_block(MPI_COMM_WORLD, 4e-3, 4e-3, 16, 16, fix_base);
    const double lapack =
      2 / std::sqrt(element_eigenvalue(*block, law, p.material.density));
    const Outcome stable = run(*block, 0.9);
    log.line("block: cell limit 2/omega_e " +
             rockcut_tests::rounded(stable.limit) + " s, LAPACK " +
             rockcut_tests::rounded(lapack) + " s");
    log.check_relative("block: the cell limit equals the element "
                       "eigenvalue's (1e-6)",
                       stable.limit,
                       lapack,
                       1e-6);
    log.check("block: 0.9 x the limit is not stopped", !stable.stopped);
    log.check_relative("block: 0.9 x the limit conserves the energy (0.1 %)",
                       stable.energy_ratio,
                       1.0,
                       1e-3);
  }
  auto bar = rockcut_tests::make_block(
    MPI_COMM_WORLD, 20e-3, 0.25e-3, 80, 1, rockcut_tests::hold_vertical);
  const double K = law.elasticity().bulk_modulus();
  const double G = law.elasticity().shear_modulus();
  const double h_over_c =
    0.25e-3 / std::sqrt((K + 4 * G / 3) / p.material.density);
  const Outcome unstable = run(*bar, 1.05);
  log.line("bar: limit " + rockcut_tests::rounded(unstable.limit) + " s, h/c " +
           rockcut_tests::rounded(h_over_c) + " s");
  log.check_relative("bar: the limit is h/c (1e-6)",
                     unstable.limit,
                     h_over_c,
                     1e-6);
  log.check("bar: 1.05 x the limit is stopped as unstable", unstable.stopped);
  log.check("bar: the message names the entry to change",
            unstable.message.find("Solver/Explicit/Time step safety factor") !=
              std::string::npos);
  auto bar_again = rockcut_tests::make_block(
    MPI_COMM_WORLD, 20e-3, 0.25e-3, 80, 1, rockcut_tests::hold_vertical);
  const Outcome stable = run(*bar_again, 0.9);
  log.check("bar: 0.9 x the limit is not stopped", !stable.stopped);
  log.check_relative("bar: 0.9 x the limit conserves the energy (0.1 %)",
                     stable.energy_ratio,
                     1.0,
                     1e-3);
  return log.exit_code();
}
