#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_q.h>

#include <deal.II/grid/grid_tools.h>

#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <rockcut/solver/boundary_conditions.h>
#include <rockcut/solver/fe_model.h>
#include <rockcut/solver/venting.h>

namespace rockcut
{
  namespace solver
  {
    template <int dim>
    FEModel<dim>::FEModel(
      const MPI_Comm                                    comm,
      const RunParameters                              &parameters,
      const std::vector<geometry::RefinementZone<dim>> &zones,
      const unsigned int                                extra_refinements)
      : FEModel(comm,
                geometry::make_distributed_sample<dim>(
                  comm,
                  parameters.sample,
                  parameters.refinement.global_refinements + extra_refinements,
                  zones),
                parameters.discretization.polynomial_degree,
                [boundary = parameters.boundary](
                  const DoFHandler<dim>     &dof_handler,
                  AffineConstraints<double> &constraints) {
                  add_support_constraints(dof_handler, boundary, constraints);
                })
    {
      chip_hold_down = parameters.hold_down.enabled;
      mud_boundaries = parameters.boundary.pressure_boundaries(dim);
      // The crack band of the crushing: a cell of size h < L softens over
      // the softening strain times L/h; a larger cell keeps it (softening
      // faster could make its return snap back).
      const double band = parameters.material.softening.band_width;
      if (band > 0)
        for (const auto &cell : triangulation->active_cell_iterators())
          if (cell->is_locally_owned())
            for (auto &point : point_history.get_data(cell))
              {
                const double h = std::pow(cell->measure(), 1.0 / dim);
                point->committed.band_factor = std::max(1.0, band / h);
                point->trial.band_factor     = std::max(1.0, band / h);
              }
    }

    template <int dim>
    FEModel<dim>::FEModel(
      const MPI_Comm                                               comm,
      std::unique_ptr<parallel::DistributedTriangulationBase<dim>> mesh,
      const unsigned int                                           degree,
      SupportBuilder                                               add_supports)
      : comm(comm)
      , triangulation(std::move(mesh))
      , fe(FE_Q<dim>(degree), dim)
      , mapping(1)
      , quadrature(degree + 1)
      , face_quadrature(degree + 1)
      , dof_handler(*triangulation)
      , eroded(triangulation->n_active_cells(), 0)
      , vented(triangulation->n_active_cells(), 0)
      , add_supports(std::move(add_supports))
    {
      dof_handler.distribute_dofs(fe);
      owned    = dof_handler.locally_owned_dofs();
      relevant = DoFTools::extract_locally_relevant_dofs(dof_handler);

      hanging_nodes.reinit(relevant);
      DoFTools::make_hanging_node_constraints(dof_handler, hanging_nodes);
      hanging_nodes.close();

      supports.reinit(relevant);
      supports.merge(hanging_nodes);
      this->add_supports(dof_handler, supports);
      supports.close();

      h_min = GridTools::minimal_cell_diameter(*triangulation) / std::sqrt(dim);

      for (const auto &cell : triangulation->active_cell_iterators())
        if (cell->is_locally_owned())
          point_history.initialize(cell, quadrature.size());
    }

    template <int dim>
    void
    FEModel<dim>::reinit_matrix(TrilinosWrappers::SparseMatrix &matrix) const
    {
      TrilinosWrappers::SparsityPattern sparsity(owned, owned, relevant, comm);
      // Contact constraints couple the components of a node, which the
      // element couplings already contain, so no constraint-specific entries
      // are needed beyond those of the supports and hanging nodes.
      DoFTools::make_sparsity_pattern(dof_handler,
                                      sparsity,
                                      supports,
                                      false,
                                      Utilities::MPI::this_mpi_process(comm));
      sparsity.compress();
      matrix.reinit(sparsity);
    }

    template <int dim>
    void
    FEModel<dim>::commit_history()
    {
      for (const auto &cell : triangulation->active_cell_iterators())
        if (cell->is_locally_owned())
          for (auto &point : point_history.get_data(cell))
            point->committed = point->trial;
    }

    template <int dim>
    void
    FEModel<dim>::rebuild_supports(
      const std::vector<types::global_dof_index> &frozen)
    {
      supports.clear();
      supports.reinit(relevant);
      supports.merge(hanging_nodes);
      add_supports(dof_handler, supports);
      for (const auto dof : frozen)
        if (!supports.is_constrained(dof))
          supports.add_line(dof);
      supports.close();
    }

    template <int dim>
    void
    FEModel<dim>::update_vented_cells()
    {
      if (chip_hold_down)
        find_vented_cells(*triangulation, eroded, mud_boundaries, vented);
      else
        vented = eroded;
    }

    template <int dim>
    void
    FEModel<dim>::reset_trial_history()
    {
      for (const auto &cell : triangulation->active_cell_iterators())
        if (cell->is_locally_owned())
          for (auto &point : point_history.get_data(cell))
            point->trial = point->committed;
    }

    template class FEModel<2>;
    template class FEModel<3>;
  } // namespace solver
} // namespace rockcut
