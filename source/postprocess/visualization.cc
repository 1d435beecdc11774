#include <deal.II/base/utilities.h>

#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_q.h>

#include <deal.II/numerics/data_out.h>

#include <rockcut/postprocess/visualization.h>

#include <fstream>
#include <unordered_map>

namespace rockcut
{
  namespace postprocess
  {
    template <int dim>
    Visualization<dim>::Visualization(const OutputParameters &parameters,
                                      const std::string      &directory)
      : parameters(parameters)
      , directory(directory)
    {}

    namespace
    {
      /** Cell averages of stress, plastic strain and plastic fraction. */
      template <int dim>
      std::vector<Vector<float>>
      cell_averages(const solver::FEModel<dim> &model)
      {
        // sxx syy szz sxy sxz syz q p eps_p plastic_fraction damage eroded
        // vented
        std::vector<Vector<float>> fields(
          13, Vector<float>(model.triangulation->n_active_cells()));
        for (const auto &cell : model.triangulation->active_cell_iterators())
          if (cell->is_locally_owned())
            {
              const auto   history = model.history(cell);
              const auto   index   = cell->active_cell_index();
              const double weight  = 1.0 / history.size();
              for (const auto &point : history)
                {
                  const SymmetricTensor<2, 3> &s             = point->stress;
                  const double                 components[6] = {
                                    s[0][0], s[1][1], s[2][2], s[0][1], s[0][2], s[1][2]};
                  for (unsigned int c = 0; c < 6; ++c)
                    fields[c](index) += weight * components[c];
                  fields[6](index) += weight * material::von_mises_stress(s);
                  fields[7](index) += weight * material::mean_pressure(s);
                  fields[8](index) +=
                    weight * point->trial.equivalent_plastic_strain;
                  fields[9](index) += weight * (point->plastic ? 1 : 0);
                  fields[10](index) += weight * point->committed.damage.damage;
                }
              fields[11](index) = model.is_eroded(cell) ? 1 : 0;
              fields[12](index) = model.is_vented(cell) ? 1 : 0;
            }
        return fields;
      }
    } // namespace

    template <int dim>
    void
    Visualization<dim>::write(const solver::FEModel<dim>          &model,
                              const TrilinosWrappers::MPI::Vector &solution,
                              const solver::ContactState<dim>     &contact,
                              const TrilinosWrappers::MPI::Vector &residual,
                              const unsigned int                   step,
                              const double                         time)
    {
      if (parameters.format == VisualizationFormat::none)
        return;
      const MPI_Comm comm = model.comm;

      // Nodal contact fields on a scalar Q_k space with the same nodes.
      DoFHandler<dim> scalar_dofs(*model.triangulation);
      scalar_dofs.distribute_dofs(FE_Q<dim>(model.fe.degree));
      const IndexSet scalar_owned = scalar_dofs.locally_owned_dofs();
      const IndexSet scalar_relevant =
        DoFTools::extract_locally_relevant_dofs(scalar_dofs);
      TrilinosWrappers::MPI::Vector pressure(scalar_owned, comm),
        active(scalar_owned, comm);
      std::unordered_map<types::global_dof_index, unsigned int> node_of;
      for (unsigned int k = 0; k < contact.nodes.size(); ++k)
        node_of[contact.nodes[k].dofs[0]] = k;
      std::vector<types::global_dof_index> system(model.fe.n_dofs_per_cell()),
        scalar(scalar_dofs.get_fe().n_dofs_per_cell());
      auto scalar_cell = scalar_dofs.begin_active();
      for (const auto &cell : model.dof_handler.active_cell_iterators())
        {
          if (cell->is_locally_owned())
            {
              cell->get_dof_indices(system);
              scalar_cell->get_dof_indices(scalar);
              for (unsigned int i = 0; i < system.size(); ++i)
                {
                  const auto pair  = model.fe.system_to_component_index(i);
                  const auto found = node_of.find(system[i]);
                  if (pair.first != 0 || found == node_of.end() ||
                      !scalar_owned.is_element(scalar[pair.second]))
                    continue;
                  const unsigned int k = found->second;
                  if (contact.active_set.is_active(k))
                    {
                      active(scalar[pair.second]) = 1;
                      pressure(scalar[pair.second]) =
                        contact.active_set.pressure(contact.nodes[k],
                                                    contact.points[k],
                                                    residual);
                    }
                }
            }
          ++scalar_cell;
        }
      pressure.compress(VectorOperation::insert);
      active.compress(VectorOperation::insert);
      TrilinosWrappers::MPI::Vector pressure_ghosted(scalar_owned,
                                                     scalar_relevant,
                                                     comm),
        active_ghosted(scalar_owned, scalar_relevant, comm);
      pressure_ghosted = pressure;
      active_ghosted   = active;

      DataOut<dim> data_out;
      data_out.attach_dof_handler(model.dof_handler);
      data_out.add_data_vector(
        solution,
        std::vector<std::string>(dim, "displacement"),
        DataOut<dim>::type_dof_data,
        std::vector<DataComponentInterpretation::DataComponentInterpretation>(
          dim, DataComponentInterpretation::component_is_part_of_vector));
      data_out.add_data_vector(scalar_dofs,
                               pressure_ghosted,
                               "contact_pressure");
      data_out.add_data_vector(scalar_dofs, active_ghosted, "active_set");

      const std::vector<Vector<float>> fields    = cell_averages(model);
      const char                      *names[13] = {"stress_xx",
                                                    "stress_yy",
                                                    "stress_zz",
                                                    "stress_xy",
                                                    "stress_xz",
                                                    "stress_yz",
                                                    "von_mises_q",
                                                    "mean_pressure_p",
                                                    "equivalent_plastic_strain",
                                                    "plastic_fraction",
                                                    "damage",
                                                    "eroded",
                                                    "vented"};
      for (unsigned int f = 0; f < 13; ++f)
        if (dim == 3 || (f != 4 && f != 5))
          data_out.add_data_vector(fields[f], names[f]);
      Vector<float> rank(model.triangulation->n_active_cells());
      rank = Utilities::MPI::this_mpi_process(comm);
      data_out.add_data_vector(rank, "mpi_rank");
      data_out.build_patches(model.mapping, model.fe.degree);

      const std::string base = "solution_" + Utilities::int_to_string(step, 5);
      if (parameters.format == VisualizationFormat::vtu)
        {
          const std::string record = data_out.write_vtu_with_pvtu_record(
            directory, "solution", step, comm, 5);
          pvd_records.emplace_back(time, record);
          if (Utilities::MPI::this_mpi_process(comm) == 0)
            {
              std::ofstream pvd(directory + "solution.pvd");
              DataOutBase::write_pvd_record(pvd, pvd_records);
            }
        }
      else
        {
          DataOutBase::DataOutFilter filter(
            DataOutBase::DataOutFilterFlags(false, true));
          data_out.write_filtered_data(filter);
          data_out.write_hdf5_parallel(filter, directory + base + ".h5", comm);
          xdmf_entries.push_back(
            data_out.create_xdmf_entry(filter, base + ".h5", time, comm));
          data_out.write_xdmf_file(xdmf_entries,
                                   directory + "solution.xdmf",
                                   comm);
        }
    }

    template class Visualization<2>;
    template class Visualization<3>;
  } // namespace postprocess
} // namespace rockcut
