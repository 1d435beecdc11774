#include <deal.II/base/mpi.h>

#include <rockcut/geometry/pdc_cutter.h>
#include <rockcut/solver/cut_metrics.h>

#include <algorithm>
#include <limits>

namespace rockcut
{
  namespace solver
  {
    template <int dim>
    BoundingBox<dim>
    swept_box(geometry::Obstacle<dim>           &obstacle,
              const geometry::ObstaclePath<dim> &path,
              const double                       margin)
    {
      Point<dim> lower, upper;
      for (unsigned int d = 0; d < dim; ++d)
        {
          lower[d] = std::numeric_limits<double>::max();
          upper[d] = -lower[d];
        }
      for (const double t : {0.0, 1.0, 2.0})
        {
          obstacle.set_translation(path.translation(t));
          const auto box = obstacle.bounding_box().get_boundary_points();
          for (unsigned int d = 0; d < dim; ++d)
            {
              lower[d] = std::min(lower[d], box.first[d] - margin);
              upper[d] = std::max(upper[d], box.second[d] + margin);
            }
        }
      obstacle.set_translation(path.translation(0));
      return BoundingBox<dim>(std::make_pair(lower, upper));
    }

    template <int dim>
    double
    nominal_cut_area(const RunParameters &p)
    {
      if (p.obstacle.type != geometry::ObstacleType::pdc_cutter)
        return 0;
      const double doc = p.cutter.depth_of_cut;
      if (dim == 2)
        return doc * p.sample.width;
      const geometry::PDCCutter<3> cutter(p.cutter);
      const unsigned int           n    = 400; // Simpson intervals
      double                       area = 0;
      for (unsigned int k = 0; k <= n; ++k)
        {
          const double weight = (k == 0 || k == n) ? 1 : (k % 2 ? 4 : 2);
          area += weight * 2 * cutter.groove_half_width(doc * k / n);
        }
      return area * doc / (3 * n);
    }

    template <int dim>
    postprocess::CutSpan
    cut_span(const RunParameters               &p,
             const geometry::ObstaclePath<dim> &path,
             const double                       stop_distance)
    {
      postprocess::CutSpan span;
      span.end = std::max(0.0, path.length() - stop_distance);
      if (p.obstacle.type != geometry::ObstacleType::pdc_cutter)
        return span;
      // The lowest point's x along the cut: x0 + s d_x.
      const double x0    = path.start()[0];
      const double along = path.direction()[0];
      if (x0 < 0 && along > 0)
        span.engaged = std::min(-x0 / along, span.end);
      return span;
    }

    template <int dim>
    ObstacleForces
    force_components(const Tensor<1, dim>              &force,
                     const geometry::ObstaclePath<dim> &path,
                     const RunParameters               &p)
    {
      const double   width = dim == 2 ? p.sample.width : 1.0;
      Tensor<1, dim> lateral;
      if (dim == 3)
        {
          lateral[0]       = -path.direction()[dim - 1];
          lateral[dim - 1] = path.direction()[0];
        }
      return {width * (force * path.direction()),
              -width * force[1],
              width * (force * lateral)};
    }

    template <int dim>
    double
    eroded_volume_below(const FEModel<dim> &model, const double floor)
    {
      double volume = 0;
      for (const auto &cell : model.triangulation->active_cell_iterators())
        if (cell->is_locally_owned() && model.is_eroded(cell) &&
            model.eroded[cell->active_cell_index()] != 3)
          {
            double low = std::numeric_limits<double>::max(), high = -low;
            for (const unsigned int v : cell->vertex_indices())
              {
                low  = std::min(low, cell->vertex(v)[1]);
                high = std::max(high, cell->vertex(v)[1]);
              }
            const double share =
              std::clamp((floor - low) / (high - low), 0.0, 1.0);
            volume += share * cell->measure();
          }
      return Utilities::MPI::sum(volume, model.comm);
    }

    template <int dim>
    void
    set_position(postprocess::StepRecord           &record,
                 const geometry::ObstaclePath<dim> &path,
                 const double                       t)
    {
      record.time         = t;
      record.cutter_x     = path.translation(t)[0];
      record.cut_distance = path.cut_distance(t);
      record.depth        = -path.translation(t)[1];
    }

    template double
    eroded_volume_below<2>(const FEModel<2> &, const double);
    template double
    eroded_volume_below<3>(const FEModel<3> &, const double);
    template void
    set_position<2>(postprocess::StepRecord &,
                    const geometry::ObstaclePath<2> &,
                    const double);
    template void
    set_position<3>(postprocess::StepRecord &,
                    const geometry::ObstaclePath<3> &,
                    const double);
    template BoundingBox<2>
    swept_box<2>(geometry::Obstacle<2> &,
                 const geometry::ObstaclePath<2> &,
                 const double);
    template BoundingBox<3>
    swept_box<3>(geometry::Obstacle<3> &,
                 const geometry::ObstaclePath<3> &,
                 const double);
    template double
    nominal_cut_area<2>(const RunParameters &);
    template postprocess::CutSpan
    cut_span<2>(const RunParameters &,
                const geometry::ObstaclePath<2> &,
                const double);
    template postprocess::CutSpan
    cut_span<3>(const RunParameters &,
                const geometry::ObstaclePath<3> &,
                const double);
    template double
    nominal_cut_area<3>(const RunParameters &);
    template ObstacleForces
    force_components<2>(const Tensor<1, 2> &,
                        const geometry::ObstaclePath<2> &,
                        const RunParameters &);
    template ObstacleForces
    force_components<3>(const Tensor<1, 3> &,
                        const geometry::ObstaclePath<3> &,
                        const RunParameters &);
  } // namespace solver
} // namespace rockcut
