// The explicit engine's view of the dofs: the MPI partition of its
// vectors, local indices of the cells' dofs, hanging-node interpolation
// and condensation, and the supported dofs.
#ifndef rockcut_explicit_dof_layout_h
#define rockcut_explicit_dof_layout_h

#include <deal.II/base/partitioner.h>

#include <deal.II/lac/la_parallel_vector.h>

#include <rockcut/geometry/exposed_surface.h>
#include <rockcut/solver/fe_model.h>

#include <array>
#include <memory>
#include <utility>
#include <vector>

namespace rockcut
{
  namespace explicit_dynamics
  {
    using namespace dealii;

    /** The vectors of the explicit engine: owned and ghost (relevant) dofs. */
    using VectorType = LinearAlgebra::distributed::Vector<double>;

    /**
     * The current position x + u of a node with reference position @p x
     * and local dof indices @p dofs (one per component) in @p u.
     */
    template <int dim>
    inline Point<dim>
    current_position(const Point<dim>                    &x,
                     const std::array<unsigned int, dim> &dofs,
                     const VectorType                    &u)
    {
      Point<dim> y = x;
      for (unsigned int d = 0; d < dim; ++d)
        y[d] += u.local_element(dofs[d]);
      return y;
    }

    /**
     * The dofs of a model as the explicit engine uses them. Vectors are
     * LinearAlgebra::distributed::Vector on the owned and relevant dofs of
     * the model; cells address them by local index (owned first, then
     * ghosts). Hanging nodes follow their masters: cell values of a
     * hanging dof are condensed onto the masters (distribute()), and after
     * a ghost update interpolate_hanging() sets the hanging values. The
     * supports (homogeneous Dirichlet conditions) are the model's support
     * constraints that are not hanging nodes.
     */
    template <int dim>
    class DofLayout
    {
    public:
      /** Build for @p model (its owned cells, in the order of the mesh). */
      explicit DofLayout(const solver::FEModel<dim> &model);

      /** A vector on this layout, zero. */
      void
      reinit(VectorType &vector) const;

      /** The locally owned cells, in the order the engine loops over them. */
      const std::vector<typename DoFHandler<dim>::active_cell_iterator> &
      cells() const
      {
        return owned_cells;
      }

      /** The local indices of the dofs of owned cell number @p c. */
      const unsigned int *
      cell_dofs(const unsigned int c) const
      {
        return &local_dofs[c * dofs_per_cell];
      }

      /** The local indices of a cell's dofs (any locally relevant cell). */
      std::vector<unsigned int>
      local_indices(
        const typename DoFHandler<dim>::active_cell_iterator &cell) const;

      /** The local index of global dof @p dof (owned or relevant). */
      unsigned int
      local_index(const types::global_dof_index dof) const
      {
        return partitioner->global_to_local(dof);
      }

      /** Whether owned cell @p c has a hanging dof. */
      bool
      has_hanging_dofs(const unsigned int c) const
      {
        return cell_has_hanging[c] != 0;
      }

      /**
       * Add @p values of the dofs @p dofs (local indices) to @p vector,
       * condensing values of hanging dofs onto their masters.
       */
      void
      distribute(const double       *values,
                 const unsigned int *dofs,
                 const unsigned int  n,
                 VectorType         &vector) const;

      /** Set the hanging entries (owned and ghost) from their masters. */
      void
      interpolate_hanging(VectorType &vector) const;

      /** Set the supported entries (owned and ghost) to zero. */
      void
      zero_supported(VectorType &vector) const;

      /** Whether local entry @p i (owned or ghost) is supported. */
      bool
      is_supported(const unsigned int i) const
      {
        return supported_mask[i] != 0;
      }

      /** Dofs per cell. */
      unsigned int dofs_per_cell;
      /** For each cell dof: its support point (node) within the cell. */
      std::vector<unsigned int> node_of_dof;
      /** For each cell dof: its vector component. */
      std::vector<unsigned int> component_of_dof;
      /** Nodes (support points) per cell. */
      unsigned int nodes_per_cell;

    private:
      std::shared_ptr<const Utilities::MPI::Partitioner>          partitioner;
      std::vector<typename DoFHandler<dim>::active_cell_iterator> owned_cells;
      std::vector<unsigned int>                                   local_dofs;
      std::vector<char> cell_has_hanging;
      /** Local index of each hanging dof and its masters (local, weight). */
      std::vector<
        std::pair<unsigned int, std::vector<std::pair<unsigned int, double>>>>
        hanging;
      /** Hanging dof local index -> position in hanging, or -1. */
      std::vector<int>          hanging_position;
      std::vector<unsigned int> supported;
      /** Per local entry (owned, then ghosts): whether it is supported. */
      std::vector<char> supported_mask;
    };

    /**
     * The local dof indices of the four vertices of a local 2D Q1 @p cell
     * of @p layout, [vertex][component].
     */
    template <int dim>
    inline std::array<std::array<unsigned int, dim>, 4>
    quadrilateral_vertex_dofs(
      const DofLayout<dim>                                 &layout,
      const typename DoFHandler<dim>::active_cell_iterator &cell)
    {
      std::array<std::array<unsigned int, dim>, 4> dofs;
      const std::vector<unsigned int> local = layout.local_indices(cell);
      for (unsigned int i = 0; i < local.size(); ++i)
        dofs[layout.node_of_dof[i]][layout.component_of_dof[i]] = local[i];
      return dofs;
    }

    /**
     * Visit the surviving (not artificial, not eroded) local 2D Q1 cells of
     * @p model near @p search_box (the centre inside the box widened by
     * twice the cell's diameter) with their vertex dofs: @p on_cell(cell,
     * dofs) for each, then @p on_face(cell, dofs, f) for each face f with
     * an exposed part on @p surface. The corner contact and the crushed
     * particles collect their cells and faces so.
     */
    template <int dim, typename CellVisitor, typename FaceVisitor>
    inline void
    visit_surface_cells(const solver::FEModel<dim>          &model,
                        const DofLayout<dim>                &layout,
                        const geometry::ExposedSurface<dim> &surface,
                        const BoundingBox<dim>              &search_box,
                        const CellVisitor                   &on_cell,
                        const FaceVisitor                   &on_face)
    {
      for (const auto &cell : model.dof_handler.active_cell_iterators())
        {
          if (cell->is_artificial() || surface.is_eroded(cell))
            continue;
          BoundingBox<dim> box = search_box;
          box.extend(2 * cell->diameter());
          if (!box.point_inside(cell->center()))
            continue;
          const auto dofs = quadrilateral_vertex_dofs(layout, cell);
          on_cell(cell, dofs);
          for (const unsigned int f : cell->face_indices())
            if (!surface.exposed_parts(cell, f).empty())
              on_face(cell, dofs, f);
        }
    }
  } // namespace explicit_dynamics
} // namespace rockcut

#endif
