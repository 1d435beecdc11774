#include <deal.II/base/mpi.h>

#include <deal.II/grid/grid_tools.h>

#include <rockcut/solver/erosion.h>
#include <rockcut/solver/face_neighbors.h>

#include <deque>
#include <limits>

namespace rockcut
{
  namespace solver
  {
    template <int dim>
    Erosion<dim>::Erosion(const ErosionParameters &parameters,
                          FEModel<dim>            &model,
                          const double             max_damage,
                          const types::boundary_id base_boundary,
                          const BoundingBox<dim>  &groove_band)
      : parameters(parameters)
      , model(model)
      , max_damage(max_damage)
      , base_boundary(base_boundary)
      , groove_band(groove_band)
    {}

    void
    RemovalTally::add(const double cell_volume, const double pressure)
    {
      ++cells;
      volume += cell_volume;
      pressure_volume += cell_volume * pressure;
    }

    RemovalTally
    RemovalTally::sum(const MPI_Comm comm) const
    {
      RemovalTally total;
      total.cells           = Utilities::MPI::sum(cells, comm);
      total.volume          = Utilities::MPI::sum(volume, comm);
      total.pressure_volume = Utilities::MPI::sum(pressure_volume, comm);
      return total;
    }

    RemovalTally &
    RemovalTally::operator+=(const RemovalTally &other)
    {
      cells += other.cells;
      volume += other.volume;
      pressure_volume += other.pressure_volume;
      return *this;
    }

    double
    RemovalTally::mean_pressure() const
    {
      return volume > 0 ? pressure_volume / volume :
                          std::numeric_limits<double>::quiet_NaN();
    }

    FailureMode
    point_failure(const material::MaterialPointState &state,
                  const ErosionParameters            &parameters,
                  const double                        max_damage)
    {
      // The damage that scales the stress decides (with a viscosity it only
      // approaches the cap, hence the relative margin).
      if (state.damage.damage >= max_damage * (1 - 1e-6) &&
          state.damage.effective_major_stress >= 0)
        return FailureMode::crack;
      const double limit =
        parameters.distortion_limit *
        (parameters.distortion_as_slip ? state.band_factor : 1.0);
      if (parameters.distortion_limit > 0 &&
          state.equivalent_plastic_strain >= limit)
        return FailureMode::distortion;
      return FailureMode::none;
    }

    template <int dim>
    FailureMode
    Erosion<dim>::has_failed(
      const typename Triangulation<dim>::active_cell_iterator &cell) const
    {
      if (parameters.groove_band_only &&
          !groove_band.point_inside(cell->center()))
        return FailureMode::none;
      const auto   history = model.history(cell);
      unsigned int cracked = 0, distorted = 0;
      for (const auto &point : history)
        {
          const FailureMode mode =
            point_failure(point->committed, parameters, max_damage);
          cracked += mode == FailureMode::crack;
          distorted += mode == FailureMode::distortion;
        }
      const unsigned int needed =
        parameters.criterion == FailureCriterion::any_point ? 1 :
                                                              history.size();
      if (cracked >= needed)
        return FailureMode::crack;
      if (cracked + distorted >= needed)
        return FailureMode::distortion;
      return FailureMode::none;
    }

    namespace
    {
      /** Copy the flags of locally owned cells to the ghost cells. */
      template <int dim>
      void
      copy_flags_to_ghosts(const Triangulation<dim> &triangulation,
                           std::vector<char>        &flags)
      {
        using Iterator = typename Triangulation<dim>::active_cell_iterator;
        GridTools::exchange_cell_data_to_ghosts<char, Triangulation<dim>>(
          triangulation,
          [&flags](const Iterator &cell) -> std_cxx17::optional<char> {
            return flags[cell->active_cell_index()];
          },
          [&flags](const Iterator &cell, const char &value) {
            flags[cell->active_cell_index()] = value;
          });
      }
    } // namespace

    template <int dim>
    void
    Erosion<dim>::exchange_flags()
    {
      copy_flags_to_ghosts(*model.triangulation, model.eroded);
    }

    namespace
    {
      /** The surviving, known cells that share a face with @p cell. */
      template <int dim, typename Model>
      std::vector<typename Triangulation<dim>::active_cell_iterator>
      surviving_neighbors(
        const typename Triangulation<dim>::active_cell_iterator &cell,
        const Model                                             &model)
      {
        std::vector<typename Triangulation<dim>::active_cell_iterator> known;
        for_each_face_neighbor(cell, [&](const auto &neighbor) {
          if (!neighbor->is_artificial() && !model.is_eroded(neighbor))
            known.push_back(neighbor);
        });
        return known;
      }
    } // namespace

    template <int dim>
    double
    Erosion<dim>::remove_fragments(unsigned int &n_cells)
    {
      using Iterator = typename Triangulation<dim>::active_cell_iterator;
      auto             &tria = *model.triangulation;
      std::vector<char> connected(tria.n_active_cells(), 0);
      // Seeds: surviving owned cells on the supported base.
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned() && !model.is_eroded(cell))
          for (const unsigned int f : cell->face_indices())
            if (cell->at_boundary(f) &&
                cell->face(f)->boundary_id() == base_boundary)
              connected[cell->active_cell_index()] = 1;

      // Flood fill over owned cells, with the ghost layer carrying the
      // front between ranks, until no rank changes any more.
      for (;;)
        {
          std::deque<Iterator> front;
          for (const auto &cell : tria.active_cell_iterators())
            if (!cell->is_artificial() && connected[cell->active_cell_index()])
              front.push_back(cell);
          unsigned int changed = 0;
          while (!front.empty())
            {
              const Iterator cell = front.front();
              front.pop_front();
              for (const auto &neighbor : surviving_neighbors<dim>(cell, model))
                if (neighbor->is_locally_owned() &&
                    !connected[neighbor->active_cell_index()])
                  {
                    connected[neighbor->active_cell_index()] = 1;
                    front.push_back(neighbor);
                    ++changed;
                  }
            }
          copy_flags_to_ghosts(tria, connected);
          if (Utilities::MPI::max(changed, model.comm) == 0)
            break;
        }

      double volume = 0;
      n_cells       = 0;
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned() && !model.is_eroded(cell) &&
            !connected[cell->active_cell_index()])
          {
            // 2: a loose fragment (1: failed), for what keeps the mass.
            model.eroded[cell->active_cell_index()] = 2;
            volume += cell->measure();
            ++n_cells;
          }
      exchange_flags();
      return volume;
    }

    template <int dim>
    bool
    Erosion<dim>::reached_by_mud(
      const typename Triangulation<dim>::active_cell_iterator &cell) const
    {
      if (touches_boundary(cell, model.mud_boundaries))
        return true;
      bool vented_neighbor = false;
      for_each_face_neighbor(cell, [&](const auto &neighbor) {
        vented_neighbor = vented_neighbor || (!neighbor->is_artificial() &&
                                              model.is_vented(neighbor));
      });
      return vented_neighbor;
    }

    template <int dim>
    void
    Erosion<dim>::freeze_orphans()
    {
      const auto                          &fe = model.fe;
      TrilinosWrappers::MPI::Vector        touched(model.owned, model.comm);
      std::vector<types::global_dof_index> dofs(fe.n_dofs_per_cell());
      Vector<double>                       ones(fe.n_dofs_per_cell());
      ones = 1.0;
      for (const auto &cell : model.dof_handler.active_cell_iterators())
        if (cell->is_locally_owned() && !model.is_eroded(cell))
          {
            cell->get_dof_indices(dofs);
            touched.add(dofs, ones);
          }
      touched.compress(VectorOperation::add);
      TrilinosWrappers::MPI::Vector ghosted(model.owned,
                                            model.relevant,
                                            model.comm);
      ghosted = touched;
      std::vector<types::global_dof_index> frozen;
      for (const auto dof : model.relevant)
        if (ghosted(dof) == 0)
          frozen.push_back(dof);
      model.rebuild_supports(frozen);
    }

    template <int dim>
    bool
    Erosion<dim>::too_distorted(
      const typename Triangulation<dim>::active_cell_iterator &cell,
      const std::function<
        CellShape(const typename Triangulation<dim>::active_cell_iterator &)>
        &shape) const
    {
      // Mesh controls, not material failure: a cell that can no longer be
      // computed stops the run wherever it is, so the erodible region does
      // not restrict them.
      if (!shape ||
          (parameters.jacobian_limit <= 0 && parameters.time_step_limit <= 0))
        return false;
      const CellShape s = shape(cell);
      return s.min_jacobian < parameters.jacobian_limit ||
             s.time_step_ratio < parameters.time_step_limit;
    }

    template <int dim>
    ErosionReport
    Erosion<dim>::erode(
      const std::function<
        CellShape(const typename Triangulation<dim>::active_cell_iterator &)>
        &shape)
    {
      ErosionReport report;
      if (!parameters.enabled)
        return report;
      double                      volume = 0;
      std::array<RemovalTally, 3> pass;
      for (const auto &cell : model.triangulation->active_cell_iterators())
        if (cell->is_locally_owned() && !model.is_eroded(cell))
          {
            FailureMode mode = has_failed(cell);
            // A sealed crack carries compression; it opens to the mud only
            // from the exposed surface inwards.
            if (mode == FailureMode::crack && parameters.sealed_cracks_stay &&
                !reached_by_mud(cell))
              mode = FailureMode::none;
            RemovalCause cause = mode == FailureMode::crack ?
                                   RemovalCause::crack :
                                   RemovalCause::strain_limit;
            if (mode == FailureMode::none && too_distorted(cell, shape))
              {
                mode  = FailureMode::distortion;
                cause = RemovalCause::shape_limit;
              }
            if (mode == FailureMode::none)
              continue;
            model.eroded[cell->active_cell_index()] = 1;
            volume += cell->measure();
            pass[static_cast<unsigned int>(cause)].add(
              cell->measure(), shape ? shape(cell).pressure : 0.0);
          }
      std::array<RemovalTally, 3> removed;
      for (unsigned int i = 0; i < pass.size(); ++i)
        {
          removed[i] = pass[i].sum(model.comm);
          tallies[i] += removed[i];
        }
      report.distortion_cells =
        removed[static_cast<unsigned int>(RemovalCause::strain_limit)].cells +
        removed[static_cast<unsigned int>(RemovalCause::shape_limit)].cells;
      report.failed_cells =
        removed[static_cast<unsigned int>(RemovalCause::crack)].cells +
        report.distortion_cells;
      report.failed_volume = Utilities::MPI::sum(volume, model.comm);
      if (report.failed_cells == 0)
        return report;
      exchange_flags();
      if (parameters.remove_fragments)
        {
          unsigned int n_fragment = 0;
          const double fragment   = remove_fragments(n_fragment);
          report.fragment_cells   = Utilities::MPI::sum(n_fragment, model.comm);
          report.fragment_volume  = Utilities::MPI::sum(fragment, model.comm);
        }
      freeze_orphans();
      model.update_vented_cells();
      total_volume += report.failed_volume + report.fragment_volume;
      return report;
    }

    template <int dim>
    unsigned int
    Erosion<dim>::remove_swept(
      const std::function<bool(const Point<dim> &)> &swept)
    {
      unsigned int removed = 0;
      for (const auto &cell : model.triangulation->active_cell_iterators())
        if (cell->is_locally_owned() && !model.is_eroded(cell))
          for (const unsigned int v : cell->vertex_indices())
            if (swept(cell->vertex(v)))
              {
                model.eroded[cell->active_cell_index()] = 3;
                ++removed;
                break;
              }
      exchange_flags();
      unsigned int fragments = 0;
      if (parameters.remove_fragments)
        {
          // The pieces the groove cuts loose go with it, flagged as it is.
          remove_fragments(fragments);
          for (char &flag : model.eroded)
            flag = flag == 2 ? 3 : flag;
        }
      freeze_orphans();
      model.update_vented_cells();
      return Utilities::MPI::sum(removed + fragments, model.comm);
    }

    template class Erosion<2>;
    template class Erosion<3>;
  } // namespace solver
} // namespace rockcut
