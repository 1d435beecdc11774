// Element erosion: failure of cells, removal of loose fragments and the
// constraints of the nodes that removal leaves behind.
#ifndef rockcut_solver_erosion_h
#define rockcut_solver_erosion_h

#include <deal.II/base/bounding_box.h>

#include <rockcut/solver/erosion_parameters.h>
#include <rockcut/solver/fe_model.h>

#include <array>
#include <functional>
#include <vector>

namespace rockcut
{
  namespace solver
  {
    /**
     * The cells one cause removed and the mean pressure they carried when
     * they went (all ranks; the pressure only where an engine measures it).
     */
    struct RemovalTally
    {
      /** Cells removed. */
      unsigned int cells = 0;
      /** Their volume, m^3 (m^2 in 2D). */
      double volume = 0;
      /**
       * Sum over them of the volume times the mean pressure -tr(sigma)/3 at
       * removal, Pa m^3 (Pa m^2 in 2D).
       */
      double pressure_volume = 0;

      /** Add a removed cell of @p volume at mean pressure @p pressure. */
      void
      add(const double volume, const double pressure);

      /** The sum over the ranks of @p comm. */
      RemovalTally
      sum(const MPI_Comm comm) const;

      /** Add the tally @p other. */
      RemovalTally &
      operator+=(const RemovalTally &other);

      /** The volume-weighted mean pressure at removal, Pa (NaN if none). */
      double
      mean_pressure() const;
    };

    /** Which removals a RemovalTally counts. */
    enum class RemovalCause
    {
      /** Open tensile cracks. */
      crack,
      /** The distortion limit (the equivalent plastic strain). */
      strain_limit,
      /** The Jacobian or the time step limit (the measured shape). */
      shape_limit
    };

    /** What one erosion pass removed (summed over ranks). */
    struct ErosionReport
    {
      /** Cells that failed (open cracks plus distortion). */
      unsigned int failed_cells = 0;
      /** Of these, cells removed by the distortion limit. */
      unsigned int distortion_cells = 0;
      /** Cells removed because their fragment came loose. */
      unsigned int fragment_cells = 0;
      /** Volume of the failed cells, m^3 (m^2 in 2D). */
      double failed_volume = 0;
      /** Volume of the removed fragments, m^3 (m^2 in 2D). */
      double fragment_volume = 0;

      /** Whether anything was removed. */
      bool
      removed_anything() const
      {
        return failed_cells + fragment_cells > 0;
      }
    };

    /**
     * The shape of a deformed cell as an explicit engine measures it, for
     * the mesh controls of the erosion (1: undistorted or not measured).
     */
    struct CellShape
    {
      /** The smallest det F over its integration points. */
      double min_jacobian = 1;
      /** Its stable time step over the one of its reference shape. */
      double time_step_ratio = 1;
      /**
       * The mean over its points of the mean pressure -tr(sigma)/3 of the
       * total stress, Pa (0 where not measured): what the cell carries.
       */
      double pressure = 0;
    };

    /**
     * Why the material point with the committed state @p state fails under
     * the erosion parameters @p parameters and the damage cap
     * @p max_damage: an open tensile crack (D >= D_max with the major
     * principal effective stress >= 0), the distortion limit, or not at
     * all. Compressive damage never fails a point.
     */
    FailureMode
    point_failure(const material::MaterialPointState &state,
                  const ErosionParameters            &parameters,
                  const double                        max_damage);

    /**
     * Element erosion in the "keep the cell, drop its contribution" design
     * (see doc/erosion.md): failed cells are flagged in FEModel::eroded,
     * which the assembler and the exposed surface read. After each pass the
     * flags are exchanged to ghost cells, the surviving cells that are not
     * connected through faces to the fixed base are removed as fragments,
     * and the dofs that no surviving cell touches are frozen (a zero update)
     * so that the Newton matrix stays regular.
     */
    template <int dim>
    class Erosion
    {
    public:
      /**
       * Erosion of @p model with cells failing at damage @p max_damage;
       * @p base_boundary is the id of the supported face.
       */
      Erosion(const ErosionParameters &parameters,
              FEModel<dim>            &model,
              const double             max_damage,
              const types::boundary_id base_boundary,
              const BoundingBox<dim>  &groove_band);

      /**
       * Remove the cells that have failed by their committed history, and,
       * if @p shape (a cell's measured shape) is given, the cells below the
       * Jacobian or the time step limit as too distorted to compute, then
       * loose fragments, and refreeze the orphan dofs.
       */
      ErosionReport
      erode(const std::function<CellShape(
              const typename Triangulation<dim>::active_cell_iterator &)>
              &shape = {});

      /**
       * Remove, before the first step, every cell with a vertex in the
       * region @p swept (a groove cut before the run), and the fragments
       * this leaves (if fragments are removed); returns the number of cells
       * removed (all ranks). They are flagged 3, leave no crushed rock and
       * are not counted in eroded_volume() or eroded_volume_below(): the
       * run did not cut them.
       */
      unsigned int
      remove_swept(const std::function<bool(const Point<dim> &)> &swept);

      /** The total eroded volume so far (all ranks), m^3 (m^2 in 2D). */
      double
      eroded_volume() const
      {
        return total_volume;
      }

      /**
       * The cells removed so far (all ranks) by the mesh controls: the
       * distortion, Jacobian and time step limits.
       */
      unsigned int
      distortion_cells() const
      {
        return removals(RemovalCause::strain_limit).cells +
               removals(RemovalCause::shape_limit).cells;
      }

      /**
       * The cells removed so far by @p cause (all ranks), with the mean
       * pressure they carried when they went (where a shape is given).
       */
      const RemovalTally &
      removals(const RemovalCause cause) const
      {
        return tallies[static_cast<unsigned int>(cause)];
      }

      /** Whether erosion is switched on. */
      bool
      enabled() const
      {
        return parameters.enabled;
      }

      /**
       * Whether a locally owned cell has failed by its committed history,
       * and how (the distortion limit only when no crack fails it).
       */
      FailureMode
      has_failed(
        const typename Triangulation<dim>::active_cell_iterator &cell) const;

    private:
      /** Copy the flags of locally owned cells to the ghost cells. */
      void
      exchange_flags();

      /** Flag surviving cells not connected to the base; returns volume. */
      double
      remove_fragments(unsigned int &n_cells);

      /**
       * Whether the mud reaches a surviving owned @p cell: a face on a
       * boundary that carries the confining pressure, or a face shared with
       * a vented eroded cell (owned or ghost).
       */
      bool
      reached_by_mud(
        const typename Triangulation<dim>::active_cell_iterator &cell) const;

      /** Freeze the dofs that no surviving cell touches. */
      void
      freeze_orphans();

      /**
       * Whether the measured @p shape of an owned @p cell (anywhere: these
       * are mesh controls) is below the Jacobian or the time step limit.
       */
      bool
      too_distorted(
        const typename Triangulation<dim>::active_cell_iterator &cell,
        const std::function<
          CellShape(const typename Triangulation<dim>::active_cell_iterator &)>
          &shape) const;

      ErosionParameters           parameters;
      FEModel<dim>               &model;
      double                      max_damage;
      types::boundary_id          base_boundary;
      BoundingBox<dim>            groove_band;
      double                      total_volume = 0;
      std::array<RemovalTally, 3> tallies;
    };
  } // namespace solver
} // namespace rockcut

#endif
