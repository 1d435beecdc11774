// The lumped mass of the explicit engine (ExplicitDynamics): its assembly,
// the selective mass scaling, the cell shapes that the time step limit
// compares, and the choice of the next time step.
#include <deal.II/base/mpi.h>

#include <rockcut/explicit/explicit_dynamics.h>

#include <cmath>

namespace rockcut
{
  namespace explicit_dynamics
  {
    template <int dim>
    void
    ExplicitDynamics<dim>::choose_next_step()
    {
      const double local =
        last_totals.healthy ? last_totals.stable_time_step : -1.0;
      stable_step = Utilities::MPI::min(local, model.comm);
      std::ostringstream where;
      where << std::setprecision(4) << "explicit step " << steps
            << " at t = " << current_time << " s: ";
      if (!(stable_step > 0) || !std::isfinite(stable_step))
        {
          where << "the solution is no longer finite or a cell has turned "
                   "inside out (the run is unstable; last time step "
                << last_step
                << " s); lower 'Solver/Explicit/Time step safety factor' or "
                   "'Contact stiffness factor', or raise the bulk viscosity";
          throw Instability(where.str());
        }
      double dt = parameters.safety_factor * step_factor() * stable_step;
      if (target_step > 0)
        dt = std::min(dt, target_step);
      if (fixed_step > 0)
        dt = fixed_step;
      if (first_step == 0)
        first_step = dt;
      if (dt < parameters.minimum_time_step_fraction * first_step)
        {
          where << "the time step collapsed to " << dt
                << " s, below 'Solver/Explicit/Minimum time step fraction' "
                   "times the first step "
                << first_step
                << " s (a cell is collapsing); refine the mesh, enable "
                   "erosion or raise the bulk viscosity";
          throw Instability(where.str());
        }
      next_step = dt;
    }

    template <int dim>
    double
    ExplicitDynamics<dim>::reassemble_mass()
    {
      const VectorType old_mass = mass;
      lumped_mass.assemble(internal.mass_flags(), mass, inverse_mass);
      double change = 0;
      for (unsigned int i = 0; i < mass.locally_owned_size(); ++i)
        change += 0.5 * (mass.local_element(i) - old_mass.local_element(i)) *
                  v.local_element(i) * v.local_element(i);
      return change;
    }

    template <int dim>
    void
    ExplicitDynamics<dim>::update_mass_scaling()
    {
      if (target_step <= 0)
        return;
      const double limit  = parameters.safety_factor * step_factor();
      unsigned int raised = 0;
      for (unsigned int c = 0; c < layout.cells().size(); ++c)
        {
          if (model.is_eroded(layout.cells()[c]))
            continue;
          const double dt = limit * internal.cell_time_step(c);
          if (dt < target_step)
            {
              const double ratio = target_step / dt;
              raised += lumped_mass.raise_scaling(
                c, lumped_mass.scaling(c) * ratio * ratio * (1 + 1e-12));
            }
        }
      if (Utilities::MPI::max(raised, model.comm) > 0)
        energy.mass_scaling_work += reassemble_mass();
    }

    template <int dim>
    void
    ExplicitDynamics<dim>::update_mass()
    {
      if (particles)
        {
          const double loose = particles->remove_loose(u, *obstacle);
          if (Utilities::MPI::this_mpi_process(model.comm) == 0)
            energy.removed_kinetic += loose;
        }
      if (Utilities::MPI::max(internal.finish_releases(), model.comm) > 0)
        energy.removed_kinetic -= reassemble_mass();
      update_mass_scaling();
    }

    template <int dim>
    solver::CellShape
    ExplicitDynamics<dim>::cell_shape(
      const typename Triangulation<dim>::active_cell_iterator &cell) const
    {
      solver::CellShape shape;
      const auto        found = cell_index.find(cell->active_cell_index());
      if (found != cell_index.end())
        {
          shape.min_jacobian    = internal.min_jacobian(found->second);
          shape.time_step_ratio = internal.time_step_ratio(found->second);
          shape.pressure        = internal.mean_pressure(found->second);
        }
      return shape;
    }

    template class ExplicitDynamics<2>;
    template class ExplicitDynamics<3>;
  } // namespace explicit_dynamics
} // namespace rockcut
