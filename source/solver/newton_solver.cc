#include <rockcut/solver/newton_solver.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <sstream>

namespace rockcut
{
  namespace solver
  {
    template <int dim>
    NewtonSolver<dim>::NewtonSolver(
      FEModel<dim>                     &model,
      MechanicsAssembler<dim>          &assembler,
      LinearSolver                     &linear_solver,
      const SolverParameters           &parameters,
      const contact::ContactParameters &contact_parameters,
      TimerOutput                      &timer)
      : model(model)
      , assembler(assembler)
      , linear_solver(linear_solver)
      , parameters(parameters)
      , contact_parameters(contact_parameters)
      , timer(timer)
      , consistent_friction(contact_parameters.consistent_friction)
      , owned_residual(model.owned, model.comm)
      , condensed(model.owned, model.comm)
      , ghosted_solution(model.owned, model.relevant, model.comm)
    {
      model.reinit_matrix(matrix);
    }

    template <int dim>
    void
    ContactState<dim>::compute_slips()
    {
      if (start_positions.size() != points.size())
        {
          // New candidates (after erosion): the slip starts now.
          start_step(obstacle_motion);
        }
      slips.resize(points.size());
      for (unsigned int i = 0; i < points.size(); ++i)
        {
          const Tensor<1, dim> relative =
            (points[i].position - start_positions[i]) - obstacle_motion;
          const Tensor<1, dim> &n = points[i].normal;
          slips[i]                = relative - (relative * n) * n;
        }
    }

    template <int dim>
    void
    NewtonSolver<dim>::build_constraints(ContactState<dim> &contact)
    {
      constraints.clear();
      constraints.reinit(model.relevant);
      contact.active_set.add_constraints(contact.nodes,
                                         contact.points,
                                         contact.slips,
                                         model.supports,
                                         constraints);
      constraints.merge(model.supports,
                        AffineConstraints<double>::no_conflicts_allowed,
                        true);
      constraints.close();
    }

    template <int dim>
    void
    NewtonSolver<dim>::evaluate(const TrilinosWrappers::MPI::Vector &solution,
                                const geometry::Obstacle<dim>       &obstacle,
                                const double                   pressure_factor,
                                ContactState<dim>             &contact,
                                TrilinosWrappers::MPI::Vector &residual)
    {
      TimerOutput::Scope scope(timer, "Assemble residual");
      ghosted_solution = solution;
      assembler.assemble_residual(ghosted_solution,
                                  pressure_factor,
                                  owned_residual);
      residual       = owned_residual;
      contact.points = contact::evaluate_contact_points(contact.nodes,
                                                        ghosted_solution,
                                                        obstacle,
                                                        contact.direction);
      contact.compute_slips();
    }

    template <int dim>
    void
    NewtonSolver<dim>::set_friction(const ContactState<dim> &contact)
    {
      if (consistent_friction)
        {
          assembler.set_nodal_loads({});
          assembler.set_friction_rows(
            contact.active_set.friction_rows(contact.nodes, contact.points));
        }
      else
        {
          assembler.set_friction_rows({});
          assembler.set_nodal_loads(
            contact.active_set.friction_loads(contact.nodes));
        }
    }

    template <int dim>
    double
    NewtonSolver<dim>::free_residual_norm()
    {
      assembler.condense_residual(constraints, condensed);
      return condensed.l2_norm();
    }

    template <int dim>
    bool
    NewtonSolver<dim>::has_tensile_contact(
      const ContactState<dim>             &contact,
      const TrilinosWrappers::MPI::Vector &residual) const
    {
      const auto   range = contact.active_set.pressure_range(contact.nodes,
                                                           contact.points,
                                                           residual);
      const double min_pressure = Utilities::MPI::min(range.first, model.comm);
      const double max_pressure = Utilities::MPI::max(range.second, model.comm);
      return min_pressure < -1e-7 * max_pressure;
    }

    template <int dim>
    double
    NewtonSolver<dim>::gap_force(const ContactState<dim> &contact) const
    {
      return std::sqrt(Utilities::MPI::sum(
        contact.active_set.squared_gap_force(contact.nodes, contact.points),
        model.comm));
    }

    template <int dim>
    NewtonReport
    NewtonSolver<dim>::solve(TrilinosWrappers::MPI::Vector &solution,
                             const geometry::Obstacle<dim> &obstacle,
                             const double                   pressure_factor,
                             ContactState<dim>             &contact,
                             TrilinosWrappers::MPI::Vector &residual)
    {
      NewtonReport report;
      linear_solver.rebuild_next();
      TrilinosWrappers::MPI::Vector update(model.owned, model.comm);
      TrilinosWrappers::MPI::Vector rhs(model.owned, model.comm);
      TrilinosWrappers::MPI::Vector trial(model.owned, model.comm);
      const double                  gap_tolerance =
        contact_parameters.gap_tolerance * model.h_min;
      double first_merit = 0;
      // Releases are barred from this iteration on (see below).
      unsigned int release_limit  = contact_parameters.release_iterations;
      unsigned int release_rounds = 0;
      try
        {
          evaluate(solution, obstacle, pressure_factor, contact, residual);
          for (unsigned int iteration = 0;; ++iteration)
            {
              const bool         allow_release = iteration < release_limit;
              const unsigned int changes       = Utilities::MPI::sum(
                contact.active_set.update(contact.nodes,
                                          contact.points,
                                          residual,
                                          contact.slips,
                                          allow_release,
                                          iteration <
                                            contact_parameters.stick_iterations,
                                          confining_load()),
                model.comm);
              set_friction(contact);
              build_constraints(contact);
              const double norm = free_residual_norm();
              // The merit adds the penalty forces that would close the gaps
              // of the active nodes. Along the Newton step the linearised
              // gaps shrink as (1 - step), so the trial merit uses that
              // prediction (second-order gap errors on curved faces are
              // left to the next iteration).
              const double gaps      = gap_force(contact);
              const double merit_now = std::hypot(norm, gaps);
              const double scale     = owned_residual.l2_norm();
              const double gap       = Utilities::MPI::max(
                contact.active_set.max_active_gap(contact.points), model.comm);
              report.residual_history.push_back(norm);
              if (!std::isfinite(norm))
                {
                  report.failure = "the residual is not finite";
                  return report;
                }
              if (changes == 0 && gap <= gap_tolerance &&
                  (norm <= parameters.relative_tolerance * scale ||
                   norm <= parameters.absolute_tolerance))
                {
                  // With releases barred, the set may hold nodes in
                  // tension: allow releases again (up to 3 rounds) rather
                  // than accept an adhesive contact.
                  if (!allow_release && release_rounds < 3 &&
                      has_tensile_contact(contact, residual))
                    {
                      release_limit =
                        iteration + 1 + contact_parameters.release_iterations;
                      ++release_rounds;
                      continue;
                    }
                  report.converged = true;
                  return report;
                }
              if (iteration == parameters.max_newton_iterations)
                {
                  report.failure = "no convergence in " +
                                   std::to_string(iteration) +
                                   " Newton iterations";
                  return report;
                }

              {
                TimerOutput::Scope scope(timer, "Assemble system");
                assembler.assemble_system(
                  ghosted_solution, pressure_factor, constraints, matrix, rhs);
              }
              update = 0;
              {
                TimerOutput::Scope scope(timer, "Linear solve");
                // Inexact Newton: solve loosely far from the solution and
                // more tightly as the merit falls (forcing term ~ merit).
                if (iteration == 0)
                  first_merit = merit_now;
                const double forcing =
                  std::min(1e-3,
                           1e-3 * merit_now / std::max(first_merit, 1e-300));
                report.linear_iterations +=
                  linear_solver.solve(matrix, update, rhs, forcing);
              }
              constraints.distribute(update);
              ++report.iterations;

              // Backtracking: keep the step length with the smallest free
              // residual, stopping at the first sufficient decrease.
              double best_norm      = std::numeric_limits<double>::max();
              double best_step      = 1;
              double evaluated_step = 1;
              for (unsigned int k = 0; k <= parameters.line_search_steps; ++k)
                {
                  evaluated_step = std::pow(0.5, k);
                  trial          = solution;
                  trial.add(evaluated_step, update);
                  evaluate(trial, obstacle, pressure_factor, contact, residual);
                  const double trial_norm =
                    std::hypot(free_residual_norm(),
                               (1 - evaluated_step) * gaps);
                  if (trial_norm < best_norm)
                    {
                      best_norm = trial_norm;
                      best_step = evaluated_step;
                    }
                  if (trial_norm <= (1 - 1e-4 * evaluated_step) * merit_now)
                    break;
                }
              solution.add(best_step, update);
              if (best_step != evaluated_step)
                evaluate(
                  solution, obstacle, pressure_factor, contact, residual);
            }
        }
      catch (const LinearSolverFailure &failure)
        {
          report.failure = failure.what();
        }
      catch (const std::runtime_error &failure)
        {
          report.failure = failure.what();
        }
      return report;
    }

    template struct ContactState<2>;
    template struct ContactState<3>;
    template class NewtonSolver<2>;
    template class NewtonSolver<3>;
  } // namespace solver
} // namespace rockcut
