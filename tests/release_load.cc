// The release load of the mechanics assembler (2 ranks), the homotopy
// r(u) - f g that 'Erosion/Release ramp steps' uses to release the forces
// of removed cells gradually:
//  - with g = r(u) and f = 1 the uncondensed residual, the condensed (free)
//    residual and the Newton right-hand side at u vanish;
//  - with f = 1/4 all three are 3/4 of their values without the load (a
//    wrong sign gives 5/4, a load missing from one of them gives 1);
//  - clearing the load gives back the residual without it.
// u is a small non-uniform displacement of a sample under the confining
// pressure, so that none of the residuals vanishes by itself.
#include <deal.II/base/mpi.h>

#include <rockcut/material/rock_material.h>
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/solver/mechanics_assembler.h>

#include <cmath>

#include "rockcut_tests.h"

#include "rockcut_test_model.h"

using namespace rockcut;
using namespace dealii;

namespace
{
  const std::string parameters_text = rockcut_tests::small_sample_2d();

  /** The three residuals the release load enters. */
  struct Residuals
  {
    double uncondensed, condensed, rhs;
  };

  /**
   * The norms of the uncondensed residual, the condensed residual and the
   * Newton right-hand side at @p u, and the uncondensed residual itself in
   * @p residual.
   */
  Residuals
  evaluate(solver::MechanicsAssembler<2>       &assembler,
           solver::FEModel<2>                  &model,
           const TrilinosWrappers::MPI::Vector &u,
           TrilinosWrappers::MPI::Vector       &residual)
  {
    TrilinosWrappers::MPI::Vector  condensed(model.owned, model.comm);
    TrilinosWrappers::MPI::Vector  rhs(model.owned, model.comm);
    TrilinosWrappers::SparseMatrix matrix;
    model.reinit_matrix(matrix);
    assembler.assemble_residual(u, 1.0, residual);
    assembler.condense_residual(model.supports, condensed);
    assembler.assemble_system(u, 1.0, model.supports, matrix, rhs);
    model.reset_trial_history();
    return {residual.l2_norm(), condensed.l2_norm(), rhs.l2_norm()};
  }

  /**
   * Check that each residual is @p ratio (written @p ratio_name) times the
   * reference one.
   */
  void
  check_ratio(rockcut_tests::Log &log,
              const std::string  &what,
              const Residuals    &value,
              const Residuals    &reference,
              const double        ratio,
              const std::string  &ratio_name)
  {
    const double scale[3]    = {reference.uncondensed,
                                reference.condensed,
                                reference.rhs};
    const double measured[3] = {value.uncondensed, value.condensed, value.rhs};
    const char  *name[3]     = {"uncondensed residual",
                                "condensed residual",
                                "Newton right-hand side"};
    for (unsigned int i = 0; i < 3; ++i)
      log.check_below(what + ": |" + name[i] + " / reference - " + ratio_name +
                        "|",
                      std::abs(measured[i] / scale[i] - ratio),
                      1e-10);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log               log;
  const MPI_Comm                   comm = MPI_COMM_WORLD;
  const RunParameters     p = read_run_parameters_from_string(parameters_text);
  const auto              model_pointer = rockcut_tests::make_model_2d(p, comm);
  solver::FEModel<2>     &model         = *model_pointer;
  const material::RockLaw law           = material::make_rock_law(p.material);
  solver::MechanicsAssembler<2> assembler(model,
                                          law,
                                          p.boundary.initial_stress(),
                                          p.boundary.confining_pressure,
                                          p.boundary.pressure_boundaries(2),
                                          1e-3);

  // A small smooth displacement (strains of order 1e-6).
  TrilinosWrappers::MPI::Vector owned_u(model.owned, comm);
  for (const auto dof : model.owned)
    owned_u[dof] = 1e-10 * std::sin(0.37 * dof);
  owned_u.compress(VectorOperation::insert);
  TrilinosWrappers::MPI::Vector u(model.owned, model.relevant, comm);
  u = owned_u;

  TrilinosWrappers::MPI::Vector r0(model.owned, comm);
  TrilinosWrappers::MPI::Vector r(model.owned, comm);
  const Residuals               reference = evaluate(assembler, model, u, r0);
  log.check("the residuals without a release load do not vanish",
            reference.uncondensed > 0 && reference.condensed > 0 &&
              reference.rhs > 0);

  assembler.set_release_load(r0, 1.0);
  check_ratio(log,
              "g = r(u), f = 1",
              evaluate(assembler, model, u, r),
              reference,
              0,
              "0");

  assembler.set_release_load(r0, 0.25);
  check_ratio(log,
              "g = r(u), f = 1/4",
              evaluate(assembler, model, u, r),
              reference,
              0.75,
              "3/4");
  r.add(-0.75, r0);
  log.check_below("f = 1/4: |r - 3/4 r(u)| / |r(u)|",
                  r.l2_norm() / reference.uncondensed,
                  1e-10);

  assembler.clear_release_load();
  check_ratio(
    log, "cleared", evaluate(assembler, model, u, r), reference, 1.0, "1");
  return log.exit_code();
}
