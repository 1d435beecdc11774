#include <rockcut/explicit/dof_layout.h>

namespace rockcut
{
  namespace explicit_dynamics
  {
    template <int dim>
    DofLayout<dim>::DofLayout(const solver::FEModel<dim> &model)
      : dofs_per_cell(model.fe.n_dofs_per_cell())
      , nodes_per_cell(model.fe.n_dofs_per_cell() / dim)
      , partitioner(
          std::make_shared<Utilities::MPI::Partitioner>(model.owned,
                                                        model.relevant,
                                                        model.comm))
    {
      for (unsigned int i = 0; i < dofs_per_cell; ++i)
        {
          component_of_dof.push_back(
            model.fe.system_to_component_index(i).first);
          node_of_dof.push_back(model.fe.system_to_component_index(i).second);
        }

      const auto &hanging_nodes = model.hanging_nodes;
      hanging_position.assign(partitioner->locally_owned_size() +
                                partitioner->n_ghost_indices(),
                              -1);
      for (const auto dof : model.relevant)
        if (hanging_nodes.is_constrained(dof))
          {
            std::vector<std::pair<unsigned int, double>> masters;
            bool                                         known = true;
            for (const auto &entry : *hanging_nodes.get_constraint_entries(dof))
              {
                known = known && model.relevant.is_element(entry.first);
                if (known)
                  masters.emplace_back(local_index(entry.first), entry.second);
              }
            // A ghost's masters may lie beyond the ghost layer; such a dof
            // belongs to no owned cell and is never read.
            if (!known)
              continue;
            hanging_position[local_index(dof)] = hanging.size();
            hanging.emplace_back(local_index(dof), masters);
          }

      std::vector<types::global_dof_index> dofs(dofs_per_cell);
      for (const auto &cell : model.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            owned_cells.push_back(cell);
            cell->get_dof_indices(dofs);
            bool any_hanging = false;
            for (const auto dof : dofs)
              {
                local_dofs.push_back(local_index(dof));
                any_hanging = any_hanging || hanging_nodes.is_constrained(dof);
              }
            cell_has_hanging.push_back(any_hanging ? 1 : 0);
          }

      supported_mask.assign(partitioner->locally_owned_size() +
                              partitioner->n_ghost_indices(),
                            0);
      for (const auto dof : model.relevant)
        if (model.supports.is_constrained(dof) &&
            !hanging_nodes.is_constrained(dof))
          {
            supported.push_back(local_index(dof));
            supported_mask[local_index(dof)] = 1;
          }
    }

    template <int dim>
    void
    DofLayout<dim>::reinit(VectorType &vector) const
    {
      vector.reinit(partitioner);
    }

    template <int dim>
    std::vector<unsigned int>
    DofLayout<dim>::local_indices(
      const typename DoFHandler<dim>::active_cell_iterator &cell) const
    {
      std::vector<types::global_dof_index> dofs(dofs_per_cell);
      cell->get_dof_indices(dofs);
      std::vector<unsigned int> local(dofs_per_cell);
      for (unsigned int i = 0; i < dofs_per_cell; ++i)
        local[i] = local_index(dofs[i]);
      return local;
    }

    template <int dim>
    void
    DofLayout<dim>::distribute(const double       *values,
                               const unsigned int *dofs,
                               const unsigned int  n,
                               VectorType         &vector) const
    {
      for (unsigned int i = 0; i < n; ++i)
        {
          const int h = hanging_position[dofs[i]];
          if (h < 0)
            vector.local_element(dofs[i]) += values[i];
          else
            for (const auto &master : hanging[h].second)
              vector.local_element(master.first) += master.second * values[i];
        }
    }

    template <int dim>
    void
    DofLayout<dim>::interpolate_hanging(VectorType &vector) const
    {
      for (const auto &[dof, masters] : hanging)
        {
          double value = 0;
          for (const auto &master : masters)
            value += master.second * vector.local_element(master.first);
          vector.local_element(dof) = value;
        }
    }

    template <int dim>
    void
    DofLayout<dim>::zero_supported(VectorType &vector) const
    {
      for (const unsigned int dof : supported)
        vector.local_element(dof) = 0;
    }

    template class DofLayout<2>;
    template class DofLayout<3>;
  } // namespace explicit_dynamics
} // namespace rockcut
