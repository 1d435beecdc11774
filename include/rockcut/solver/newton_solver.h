// Semi-smooth Newton for one load step: plasticity and the contact active
// set iterated together, with a backtracking line search.
#ifndef rockcut_solver_newton_solver_h
#define rockcut_solver_newton_solver_h

#include <deal.II/base/timer.h>

#include <rockcut/contact/contact_law.h>
#include <rockcut/contact/contact_parameters.h>
#include <rockcut/solver/linear_solver.h>
#include <rockcut/solver/mechanics_assembler.h>

#include <string>
#include <vector>

namespace rockcut
{
  namespace solver
  {
    using namespace dealii;

    /** The contact data of a run: candidates, their state and the set. */
    template <int dim>
    struct ContactState
    {
      /** Candidate nodes. */
      std::vector<contact::ContactNode<dim>> nodes;
      /** Gap and normal at the current iterate. */
      std::vector<contact::ContactPoint<dim>> points;
      /** The active set. */
      contact::ContactActiveSet<dim> active_set;
      /** How the constraint direction and the gap are measured. */
      geometry::ContactDirection direction;
      /** Deformed node positions at the start of the load step. */
      std::vector<Point<dim>> start_positions = {};
      /** The obstacle's translation over the load step, m. */
      Tensor<1, dim> obstacle_motion = {};
      /** Tangential slip of each node relative to the obstacle, m. */
      std::vector<Tensor<1, dim>> slips = {};

      /**
       * Take the current deformed positions as the start of a load step in
       * which the obstacle moves by @p motion.
       */
      void
      start_step(const Tensor<1, dim> &motion)
      {
        start_positions.clear();
        for (const auto &point : points)
          start_positions.push_back(point.position);
        obstacle_motion = motion;
      }

      /** Recompute the slips from the current contact points. */
      void
      compute_slips();
    };

    /** What happened in one Newton solve. */
    struct NewtonReport
    {
      /** Whether the step converged. */
      bool converged = false;
      /** Newton iterations (linear solves). */
      unsigned int iterations = 0;
      /** Linear solver iterations summed over the Newton iterations. */
      unsigned int linear_iterations = 0;
      /** Norm of the free residual at each iterate. */
      std::vector<double> residual_history;
      /** Why it failed, if it did. */
      std::string failure;
    };

    /**
     * Newton's method for one load step. Each iteration updates the active
     * set from the residual and the gaps, turns it into constraints on the
     * update (step-42 style), solves the tangent system and backtracks
     * along the update until the free residual decreases. It converges when
     * the active set no longer changes, the free residual is below the
     * tolerance and the active gaps are closed.
     */
    template <int dim>
    class NewtonSolver
    {
    public:
      /** Bind to the model, the assembler and the linear solver. */
      NewtonSolver(FEModel<dim>                     &model,
                   MechanicsAssembler<dim>          &assembler,
                   LinearSolver                     &linear_solver,
                   const SolverParameters           &parameters,
                   const contact::ContactParameters &contact_parameters,
                   TimerOutput                      &timer);

      /**
       * Solve the step with the obstacle at its current placement, starting
       * from (and returning in) @p solution (owned). On return @p residual
       * (ghosted) holds r at the final iterate and @p contact its state.
       */
      NewtonReport
      solve(TrilinosWrappers::MPI::Vector &solution,
            const geometry::Obstacle<dim> &obstacle,
            const double                   pressure_factor,
            ContactState<dim>             &contact,
            TrilinosWrappers::MPI::Vector &residual);

      /**
       * Choose how the friction of slipping nodes is linearised: true for
       * the consistent rows, false for the fixed-point loads.
       */
      void
      set_consistent_friction(const bool consistent)
      {
        consistent_friction = consistent;
      }

      /** Whether the friction is linearised consistently. */
      bool
      uses_consistent_friction() const
      {
        return consistent_friction;
      }

    private:
      /**
       * Give the assembler the friction of the slipping nodes of the last
       * active-set update, as rows or as loads.
       */
      void
      set_friction(const ContactState<dim> &contact);

      /**
       * The confining pressure's nodal load for the friction on the total
       * normal stress ('Contact/Friction on total normal stress'), else
       * nullptr.
       */
      const TrilinosWrappers::MPI::Vector *
      confining_load() const
      {
        return contact_parameters.friction_on_total_normal_stress ?
                 &assembler.confining_load() :
                 nullptr;
      }

      /** Supports, hanging nodes and the active contact constraints. */
      void
      build_constraints(ContactState<dim> &contact);

      /** Residual at @p solution: ghosted copy, assembly, contact points. */
      void
      evaluate(const TrilinosWrappers::MPI::Vector &solution,
               const geometry::Obstacle<dim>       &obstacle,
               const double                         pressure_factor,
               ContactState<dim>                   &contact,
               TrilinosWrappers::MPI::Vector       &residual);

      /** Norm of the residual condensed with the current constraints. */
      double
      free_residual_norm();

      /**
       * Whether an active contact node carries a tensile pressure (below
       * -1e-7 times the largest pressure) at @p residual.
       */
      bool
      has_tensile_contact(const ContactState<dim>             &contact,
                          const TrilinosWrappers::MPI::Vector &residual) const;

      /**
       * The norm of the penalty forces c A gap that would close the gaps of
       * the active nodes; with the free residual it forms the line-search
       * merit.
       */
      double
      gap_force(const ContactState<dim> &contact) const;

      FEModel<dim>              &model;
      MechanicsAssembler<dim>   &assembler;
      LinearSolver              &linear_solver;
      SolverParameters           parameters;
      contact::ContactParameters contact_parameters;
      TimerOutput               &timer;
      bool                       consistent_friction;

      AffineConstraints<double>      constraints;
      TrilinosWrappers::SparseMatrix matrix;
      TrilinosWrappers::MPI::Vector  owned_residual;
      TrilinosWrappers::MPI::Vector  condensed;
      TrilinosWrappers::MPI::Vector  ghosted_solution;
    };
  } // namespace solver
} // namespace rockcut

#endif
