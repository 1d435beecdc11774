#include <deal.II/base/mpi.h>

#include <deal.II/fe/fe_values.h>

#include <rockcut/explicit/lumped_mass.h>

#include <limits>

namespace rockcut
{
  namespace explicit_dynamics
  {
    template <int dim>
    LumpedMass<dim>::LumpedMass(const solver::FEModel<dim> &model,
                                const DofLayout<dim>       &layout,
                                const double                density)
      : density(density)
      , layout(layout)
      , nodes_per_cell(layout.nodes_per_cell)
      , factor(layout.cells().size(), 1.0)
    {
      FEValues<dim> values(model.mapping,
                           model.fe,
                           model.quadrature,
                           update_values | update_JxW_values);
      cell_node_mass.assign(layout.cells().size() * nodes_per_cell, 0.0);
      for (unsigned int c = 0; c < layout.cells().size(); ++c)
        {
          values.reinit(layout.cells()[c]);
          for (unsigned int i = 0; i < layout.dofs_per_cell; ++i)
            if (layout.component_of_dof[i] == 0)
              for (unsigned int q = 0; q < values.n_quadrature_points; ++q)
                cell_node_mass[c * nodes_per_cell + layout.node_of_dof[i]] +=
                  density * values.shape_value_component(i, q, 0) *
                  values.JxW(q);
        }
    }

    template <int dim>
    void
    LumpedMass<dim>::assemble(const std::vector<char> &carries,
                              VectorType              &mass,
                              VectorType              &inverse) const
    {
      mass = 0;
      std::vector<double> values(layout.dofs_per_cell);
      for (unsigned int c = 0; c < layout.cells().size(); ++c)
        {
          if (!carries[c])
            continue;
          for (unsigned int i = 0; i < layout.dofs_per_cell; ++i)
            values[i] = factor[c] * node_mass(c, layout.node_of_dof[i]);
          layout.distribute(values.data(),
                            layout.cell_dofs(c),
                            layout.dofs_per_cell,
                            mass);
        }
      mass.compress(VectorOperation::add);
      mass.update_ghost_values();
      inverse = 0;
      for (unsigned int i = 0; i < mass.locally_owned_size(); ++i)
        inverse.local_element(i) =
          mass.local_element(i) > 0 ? 1.0 / mass.local_element(i) : 0.0;
    }

    template <int dim>
    bool
    LumpedMass<dim>::raise_scaling(const unsigned int c, const double s)
    {
      if (s <= factor[c])
        return false;
      factor[c] = s;
      return true;
    }

    template <int dim>
    MassScalingReport
    LumpedMass<dim>::report(const solver::FEModel<dim> &model) const
    {
      MassScalingReport r;
      Point<3>          lower, upper;
      for (unsigned int d = 0; d < 3; ++d)
        {
          lower[d] = std::numeric_limits<double>::max();
          upper[d] = -lower[d];
        }
      for (unsigned int c = 0; c < layout.cells().size(); ++c)
        {
          if (model.is_eroded(layout.cells()[c]))
            continue;
          double cell_mass = 0;
          for (unsigned int a = 0; a < nodes_per_cell; ++a)
            cell_mass += node_mass(c, a);
          r.physical_mass += cell_mass;
          r.added_mass += (factor[c] - 1) * cell_mass;
          r.largest_factor = std::max(r.largest_factor, factor[c]);
          if (factor[c] > 1)
            {
              ++r.scaled_cells;
              const Point<dim> centre = layout.cells()[c]->center();
              for (unsigned int d = 0; d < dim; ++d)
                {
                  lower[d] = std::min(lower[d], centre[d]);
                  upper[d] = std::max(upper[d], centre[d]);
                }
            }
        }
      const MPI_Comm comm = model.comm;
      r.physical_mass     = Utilities::MPI::sum(r.physical_mass, comm);
      r.added_mass        = Utilities::MPI::sum(r.added_mass, comm);
      r.scaled_cells      = Utilities::MPI::sum(r.scaled_cells, comm);
      r.largest_factor    = Utilities::MPI::max(r.largest_factor, comm);
      for (unsigned int d = 0; d < 3; ++d)
        {
          lower[d] = d < dim ? Utilities::MPI::min(lower[d], comm) : 0;
          upper[d] = d < dim ? Utilities::MPI::max(upper[d], comm) : 0;
        }
      r.region = BoundingBox<3>(std::make_pair(lower, upper));
      return r;
    }

    template class LumpedMass<2>;
    template class LumpedMass<3>;
  } // namespace explicit_dynamics
} // namespace rockcut
