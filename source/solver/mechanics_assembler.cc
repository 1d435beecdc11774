#include <deal.II/base/mpi.h>

#include <deal.II/fe/fe_values.h>

#include <rockcut/material/elasticity.h>
#include <rockcut/solver/mechanics_assembler.h>

#include <algorithm>
#include <array>
#include <map>

namespace rockcut
{
  namespace solver
  {
    template <int dim>
    MechanicsAssembler<dim>::MechanicsAssembler(
      FEModel<dim>                       &model,
      const material::RockLaw            &law,
      const SymmetricTensor<2, 3>        &initial_stress,
      const double                        pressure,
      const std::set<types::boundary_id> &pressure_boundaries,
      const double                        apex_stiffness)
      : model(model)
      , law(law)
      , initial_stress(initial_stress)
      , pressure(pressure)
      , pressure_surface(pressure_boundaries)
      , apex_stiffness(apex_stiffness)
      , values(model.mapping,
               model.fe,
               model.quadrature,
               update_gradients | update_JxW_values)
      , face_values(model.mapping,
                    model.fe,
                    model.face_quadrature,
                    update_values | update_normal_vectors | update_JxW_values)
      , subface_values(model.mapping,
                       model.fe,
                       model.face_quadrature,
                       update_values | update_normal_vectors |
                         update_JxW_values)
      , cell_pressure_load(model.fe.n_dofs_per_cell())
      , owned_pressure_load(model.owned, model.comm)
      , pressure_load(model.owned, model.relevant, model.comm)
    {
      pressure_surface.set_eroded_flags(&model.eroded);
      pressure_surface.set_vented_flags(&model.vented);
    }

    template <int dim>
    void
    MechanicsAssembler<dim>::assemble_cell(
      const typename DoFHandler<dim>::active_cell_iterator &cell,
      const TrilinosWrappers::MPI::Vector                  &displacement,
      const double                                          pressure_factor,
      Vector<double>                                       &cell_residual,
      FullMatrix<double>                                   *cell_matrix)
    {
      const unsigned int                   n_dofs = model.fe.n_dofs_per_cell();
      const unsigned int                   n_q    = model.quadrature.size();
      const FEValuesExtractors::Vector     u(0);
      std::vector<SymmetricTensor<2, dim>> strains(n_q);
      std::vector<SymmetricTensor<2, 3>>   test_strain(n_dofs);
      cell_residual      = 0;
      cell_pressure_load = 0;
      if (cell_matrix)
        *cell_matrix = 0;
      if (model.is_eroded(cell))
        return;
      values.reinit(cell);
      values[u].get_function_symmetric_gradients(displacement, strains);
      if (mean_dilatation)
        {
          std::vector<double> divergences(n_q);
          values[u].get_function_divergences(displacement, divergences);
          dilatation.reinit(values, divergences);
        }

      const auto   history = model.history(cell);
      const double element_length =
        std::pow(cell->measure(), 1.0 / dim); // L_e of the damage
      const SymmetricTensor<2, 3> I = unit_symmetric_tensor<3>();

      for (unsigned int q = 0; q < n_q; ++q)
        {
          SymmetricTensor<2, 3> strain = material::embed_in_3d<dim>(strains[q]);
          if (mean_dilatation)
            strain += dilatation.strain_correction(q) * I;
          const material::MaterialResponse response =
            law.evaluate(strain,
                         history[q]->committed,
                         initial_stress,
                         time_increment,
                         element_length);
          record_point(*history[q], response);

          const double JxW = values.JxW(q);
          for (unsigned int i = 0; i < n_dofs; ++i)
            {
              test_strain[i] =
                material::embed_in_3d<dim>(values[u].symmetric_gradient(i, q));
              if (mean_dilatation)
                test_strain[i] += dilatation.test_correction(i, q) * I;
              cell_residual(i) += (response.stress * test_strain[i]) * JxW;
            }
          if (cell_matrix)
            {
              // At the apex the exact tangent loses (almost) all stiffness;
              // a fraction of the elastic stiffness keeps the Newton matrix
              // regular. The residual, and so the solution, is unchanged.
              const SymmetricTensor<4, 3> tangent =
                response.return_type == material::ReturnType::apex ?
                  response.tangent +
                    apex_stiffness * law.elasticity().stiffness() :
                  response.tangent;
              for (unsigned int i = 0; i < n_dofs; ++i)
                {
                  const SymmetricTensor<2, 3> row = test_strain[i] * tangent;
                  for (unsigned int j = 0; j < n_dofs; ++j)
                    (*cell_matrix)(i, j) += (row * test_strain[j]) * JxW;
                }
            }
        }

      add_pressure_load(cell, pressure_factor, cell_residual);
    }

    template <int dim>
    void
    MechanicsAssembler<dim>::add_pressure_load(
      const typename DoFHandler<dim>::active_cell_iterator &cell,
      const double                                          pressure_factor,
      Vector<double>                                       &cell_residual)
    {
      cell_pressure_load = 0;
      if (pressure == 0 || pressure_factor == 0)
        return;
      const FEValuesExtractors::Vector u(0);
      for (const unsigned int f : cell->face_indices())
        for (const unsigned int part : pressure_surface.exposed_parts(cell, f))
          {
            const FEValuesBase<dim> &face = reinit_face(cell, f, part);
            for (unsigned int q = 0; q < model.face_quadrature.size(); ++q)
              {
                const Tensor<1, dim> traction =
                  -pressure * pressure_factor * face.normal_vector(q);
                for (unsigned int i = 0; i < cell_residual.size(); ++i)
                  {
                    const double load =
                      face[u].value(i, q) * traction * face.JxW(q);
                    cell_residual(i) -= load;
                    cell_pressure_load(i) += load;
                  }
              }
          }
    }

    template <int dim>
    void
    MechanicsAssembler<dim>::record_point(
      PointHistory                     &point,
      const material::MaterialResponse &response)
    {
      point.record(response);
      if (point.plastic)
        ++local_statistics.n_plastic;
      if (response.return_type == material::ReturnType::apex)
        ++local_statistics.n_apex;
      local_statistics.max_relative_yield =
        std::max(local_statistics.max_relative_yield,
                 point.relative_yield_function);
    }

    template <int dim>
    const FEValuesBase<dim> &
    MechanicsAssembler<dim>::reinit_face(
      const typename DoFHandler<dim>::active_cell_iterator &cell,
      const unsigned int                                    face_no,
      const unsigned int                                    part)
    {
      if (part == geometry::ExposedSurface<dim>::whole_face)
        {
          face_values.reinit(cell, face_no);
          return face_values;
        }
      subface_values.reinit(cell, face_no, part);
      return subface_values;
    }

    template <int dim>
    void
    MechanicsAssembler<dim>::assemble_residual(
      const TrilinosWrappers::MPI::Vector &displacement,
      const double                         pressure_factor,
      TrilinosWrappers::MPI::Vector       &residual)
    {
      local_statistics = PlasticityStatistics();
      cell_residuals.clear();
      cell_dofs.clear();
      residual                  = 0;
      owned_pressure_load       = 0;
      const unsigned int n_dofs = model.fe.n_dofs_per_cell();
      for (const auto &cell : model.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            cell_residuals.emplace_back(n_dofs);
            cell_dofs.emplace_back(n_dofs);
            assemble_cell(cell,
                          displacement,
                          pressure_factor,
                          cell_residuals.back(),
                          nullptr);
            cell->get_dof_indices(cell_dofs.back());
            residual.add(cell_dofs.back(), cell_residuals.back());
            if (cell_pressure_load.linfty_norm() > 0)
              owned_pressure_load.add(cell_dofs.back(), cell_pressure_load);
          }
      residual.compress(VectorOperation::add);
      owned_pressure_load.compress(VectorOperation::add);
      pressure_load = owned_pressure_load;
      if (release_factor != 0)
        {
          for (const auto &load : release_loads)
            residual[load.first] -= release_factor * load.second;
          residual.compress(VectorOperation::insert);
        }
    }

    template <int dim>
    void
    MechanicsAssembler<dim>::set_release_load(
      const TrilinosWrappers::MPI::Vector &offset,
      const double                         factor)
    {
      release_loads.clear();
      release_factor = factor;
      for (const auto dof : offset.locally_owned_elements())
        if (offset[dof] != 0)
          release_loads.emplace_back(dof, offset[dof]);
    }

    template <int dim>
    void
    MechanicsAssembler<dim>::condense_residual(
      const AffineConstraints<double> &constraints,
      TrilinosWrappers::MPI::Vector   &condensed) const
    {
      condensed = 0;
      Vector<double> cell_residual;
      for (unsigned int c = 0; c < cell_residuals.size(); ++c)
        {
          // Copy a cell residual only when friction rows change it.
          const Vector<double> *condensed_cell = &cell_residuals[c];
          if (!friction_dofs.empty())
            {
              cell_residual = cell_residuals[c];
              apply_friction_rows(cell_dofs[c], cell_residual, nullptr);
              condensed_cell = &cell_residual;
            }
          constraints.distribute_local_to_global(*condensed_cell,
                                                 cell_dofs[c],
                                                 condensed);
        }
      add_nodal_loads(constraints, -1.0, condensed);
      condensed.compress(VectorOperation::add);
    }

    template <int dim>
    void
    MechanicsAssembler<dim>::assemble_system(
      const TrilinosWrappers::MPI::Vector &displacement,
      const double                         pressure_factor,
      const AffineConstraints<double>     &constraints,
      TrilinosWrappers::SparseMatrix      &matrix,
      TrilinosWrappers::MPI::Vector       &rhs)
    {
      local_statistics                            = PlasticityStatistics();
      matrix                                      = 0;
      rhs                                         = 0;
      const unsigned int                   n_dofs = model.fe.n_dofs_per_cell();
      FullMatrix<double>                   cell_matrix(n_dofs, n_dofs);
      Vector<double>                       cell_residual(n_dofs);
      std::vector<types::global_dof_index> dofs(n_dofs);
      for (const auto &cell : model.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            assemble_cell(
              cell, displacement, pressure_factor, cell_residual, &cell_matrix);
            cell_residual *= -1;
            cell->get_dof_indices(dofs);
            apply_friction_rows(dofs, cell_residual, &cell_matrix);
            constraints.distribute_local_to_global(
              cell_matrix, cell_residual, dofs, matrix, rhs);
          }
      add_nodal_loads(constraints, 1.0, rhs);
      matrix.compress(VectorOperation::add);
      rhs.compress(VectorOperation::add);
    }

    template <int dim>
    void
    MechanicsAssembler<dim>::set_friction_rows(
      const std::vector<contact::FrictionRow<dim>> &rows)
    {
      friction_rows = rows;
      friction_dofs.clear();
      for (unsigned int r = 0; r < rows.size(); ++r)
        for (unsigned int d = 0; d < dim; ++d)
          friction_dofs[rows[r].dofs[d]] = {r, d};
    }

    template <int dim>
    void
    MechanicsAssembler<dim>::apply_friction_rows(
      const std::vector<types::global_dof_index> &dofs,
      Vector<double>                             &cell_vector,
      FullMatrix<double>                         *cell_matrix) const
    {
      if (friction_dofs.empty())
        return;
      // local index of each component of each friction node of the cell
      std::map<unsigned int, std::array<int, dim>> nodes;
      for (unsigned int i = 0; i < dofs.size(); ++i)
        {
          const auto hit = friction_dofs.find(dofs[i]);
          if (hit == friction_dofs.end())
            continue;
          auto inserted =
            nodes.emplace(hit->second.first, std::array<int, dim>());
          if (inserted.second)
            inserted.first->second.fill(-1);
          inserted.first->second[hit->second.second] = i;
        }
      const unsigned int  n_columns = cell_matrix ? cell_matrix->n() : 0;
      std::vector<double> normal_row(n_columns);
      for (const auto &[r, local] : nodes)
        {
          const contact::FrictionRow<dim> &row = friction_rows[r];
          Assert(std::find(local.begin(), local.end(), -1) == local.end(),
                 ExcInternalError());
          double normal_value = 0;
          std::fill(normal_row.begin(), normal_row.end(), 0.0);
          for (unsigned int e = 0; e < dim; ++e)
            {
              normal_value += row.normal[e] * cell_vector(local[e]);
              for (unsigned int j = 0; j < n_columns; ++j)
                normal_row[j] += row.normal[e] * (*cell_matrix)(local[e], j);
            }
          for (unsigned int d = 0; d < dim; ++d)
            {
              const double w = row.mu * row.direction[d];
              cell_vector(local[d]) -= w * normal_value;
              for (unsigned int j = 0; j < n_columns; ++j)
                (*cell_matrix)(local[d], j) -= w * normal_row[j];
            }
        }
    }

    template <int dim>
    void
    MechanicsAssembler<dim>::add_nodal_loads(
      const AffineConstraints<double> &constraints,
      const double                     sign,
      TrilinosWrappers::MPI::Vector   &vector) const
    {
      Vector<double>                       value(1);
      std::vector<types::global_dof_index> dof(1);
      for (const auto &load : nodal_loads)
        {
          dof[0]   = load.first;
          value(0) = sign * load.second;
          constraints.distribute_local_to_global(value, dof, vector);
        }
      for (const auto &load : release_loads)
        {
          dof[0]   = load.first;
          value(0) = sign * release_factor * load.second;
          constraints.distribute_local_to_global(value, dof, vector);
        }
      // The constant part mu normal_offset s of the friction rows, once per
      // node (by its owner): r - mu (n . r + normal_offset) s = 0.
      for (const auto &row : friction_rows)
        if (row.normal_offset != 0 && model.owned.is_element(row.dofs[0]))
          for (unsigned int d = 0; d < dim; ++d)
            {
              dof[0]   = row.dofs[d];
              value(0) = sign * row.mu * row.normal_offset * row.direction[d];
              constraints.distribute_local_to_global(value, dof, vector);
            }
    }

    template <int dim>
    PlasticityStatistics
    MechanicsAssembler<dim>::statistics() const
    {
      PlasticityStatistics global;
      global.n_plastic =
        Utilities::MPI::sum(local_statistics.n_plastic, model.comm);
      global.n_apex = Utilities::MPI::sum(local_statistics.n_apex, model.comm);
      global.max_relative_yield =
        Utilities::MPI::max(local_statistics.max_relative_yield, model.comm);
      return global;
    }

    template class MechanicsAssembler<2>;
    template class MechanicsAssembler<3>;
  } // namespace solver
} // namespace rockcut
