// The discrete model: mesh, finite element, dofs, index sets, supports and
// the quadrature-point history.
#ifndef rockcut_solver_fe_model_h
#define rockcut_solver_fe_model_h

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/quadrature_point_data.h>

#include <deal.II/distributed/tria_base.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <rockcut/material/drucker_prager_plasticity.h>
#include <rockcut/parameters/run_parameters.h>

#include <functional>
#include <memory>
#include <set>

namespace rockcut
{
  namespace solver
  {
    using namespace dealii;

    /**
     * History of one quadrature point: the state at the end of the last
     * converged load step and the trial state of the current iterate.
     */
    struct PointHistory
    {
      /** State at the last converged step. */
      material::MaterialPointState committed;
      /** State of the current Newton iterate. */
      material::MaterialPointState trial;
      /** Stress of the current iterate (3D), for output and checks. */
      SymmetricTensor<2, 3> stress;
      /** Yield function over yield stress at the current iterate. */
      double relative_yield_function = 0;
      /** Whether the current iterate yields here. */
      bool plastic = false;

      /**
       * Take the rock law's answer @p response as the current iterate: its
       * state, stress, whether it yields and its relative yield function.
       */
      void
      record(const material::MaterialResponse &response)
      {
        trial   = response.state;
        stress  = response.stress;
        plastic = response.return_type != material::ReturnType::elastic;
        relative_yield_function = material::relative_yield_function(response);
      }
    };

    /**
     * The finite element discretisation of the rock sample for one mesh:
     * the distributed triangulation, the Q_k vector element, the dofs and
     * their index sets, the constraints of hanging nodes and supports, the
     * sparsity pattern and the quadrature-point history.
     */
    template <int dim>
    class FEModel
    {
    public:
      /**
       * Build the mesh (with the given extra global refinements) and
       * everything on it.
       */
      FEModel(const MPI_Comm                                    comm,
              const RunParameters                              &parameters,
              const std::vector<geometry::RefinementZone<dim>> &zones,
              const unsigned int extra_refinements);

      /** Adds the homogeneous support constraints of a model's mesh. */
      using SupportBuilder = std::function<void(const DoFHandler<dim> &,
                                                AffineConstraints<double> &)>;

      /**
       * Build everything on a given mesh (e.g. a triaxial specimen) with
       * Q_@p degree elements and the supports that @p add_supports adds.
       */
      FEModel(const MPI_Comm                                               comm,
              std::unique_ptr<parallel::DistributedTriangulationBase<dim>> mesh,
              const unsigned int degree,
              SupportBuilder     add_supports);

      /** Reinitialise @p matrix with the sparsity of the Newton system. */
      void
      reinit_matrix(TrilinosWrappers::SparseMatrix &matrix) const;

      /** Copy every trial state to committed (after a converged step). */
      void
      commit_history();

      /**
       * Rebuild the support constraints: hanging nodes, the supports, and a
       * zero update for every dof in @p frozen (nodes that no surviving
       * cell touches).
       */
      void
      rebuild_supports(const std::vector<types::global_dof_index> &frozen);

      /** Whether @p cell has been eroded (owned or ghost cell). */
      template <typename CellIterator>
      bool
      is_eroded(const CellIterator &cell) const
      {
        return eroded[cell->active_cell_index()] != 0;
      }

      /** Whether @p cell is eroded and vented (owned or ghost cell). */
      template <typename CellIterator>
      bool
      is_vented(const CellIterator &cell) const
      {
        return vented[cell->active_cell_index()] != 0;
      }

      /**
       * Recompute the vented flags from the eroded flags (both valid on
       * owned and ghost cells): with the chip hold-down the eroded cells
       * the mud reaches from the pressure boundaries (find_vented_cells()),
       * without it every eroded cell. Call it whenever cells are eroded.
       */
      void
      update_vented_cells();

      /** Reset every trial state to committed (after a failed attempt). */
      void
      reset_trial_history();

      /** The history of the quadrature points of a locally owned cell. */
      std::vector<std::shared_ptr<PointHistory>>
      history(const typename Triangulation<dim>::cell_iterator &cell)
      {
        return point_history.get_data(cell);
      }

      /** Read-only history of a locally owned cell. */
      std::vector<std::shared_ptr<const PointHistory>>
      history(const typename Triangulation<dim>::cell_iterator &cell) const
      {
        return point_history.get_data(cell);
      }

      /** The communicator. */
      MPI_Comm comm;
      /** The distributed mesh. */
      std::unique_ptr<parallel::DistributedTriangulationBase<dim>>
        triangulation;
      /** Q_k^dim. */
      FESystem<dim> fe;
      /** Straight-sided cells: the linear mapping is exact. */
      MappingQ<dim> mapping;
      /** Degree + 1 Gauss points per direction. */
      QGauss<dim> quadrature;
      /** Face quadrature of the same order. */
      QGauss<dim - 1> face_quadrature;
      /** The dofs. */
      DoFHandler<dim> dof_handler;
      /** Locally owned dofs. */
      IndexSet owned;
      /** Locally relevant dofs. */
      IndexSet relevant;
      /** Hanging-node constraints only (closed). */
      AffineConstraints<double> hanging_nodes;
      /** Hanging nodes and the homogeneous support conditions (closed). */
      AffineConstraints<double> supports;
      /** The smallest cell diameter over all ranks, in m. */
      double h_min = 0;
      /**
       * Eroded-cell flags by active cell index, valid on locally owned and
       * ghost cells: 0 alive, 1 failed, 2 removed with a loose fragment, 3
       * removed before the run (a pre-cut groove).
       * An eroded cell stays in the mesh but carries no stiffness, load or
       * mass.
       */
      std::vector<char> eroded;
      /**
       * Vented-cell flags by active cell index, valid on locally owned and
       * ghost cells: the eroded cells whose exposed faces carry the
       * confining pressure (update_vented_cells()).
       */
      std::vector<char> vented;
      /**
       * Whether sealed eroded cells keep the mud out ('Erosion/Chip
       * hold-down'); false for a model built on a given mesh.
       */
      bool chip_hold_down = false;
      /** The boundaries open to the mud: those carrying the pressure. */
      std::set<types::boundary_id> mud_boundaries;

    private:
      /** The support conditions, for rebuild_supports(). */
      SupportBuilder add_supports;
      CellDataStorage<typename Triangulation<dim>::cell_iterator, PointHistory>
        point_history;
    };
  } // namespace solver
} // namespace rockcut

#endif
