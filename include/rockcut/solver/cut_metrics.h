// What the run engines share about the cut: the box the obstacle sweeps,
// the nominal cut area and the components of the force on the obstacle.
#ifndef rockcut_solver_cut_metrics_h
#define rockcut_solver_cut_metrics_h

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/tensor.h>

#include <rockcut/geometry/obstacle.h>
#include <rockcut/geometry/obstacle_setup.h>
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/postprocess/results.h>
#include <rockcut/solver/fe_model.h>

namespace rockcut
{
  namespace solver
  {
    using namespace dealii;

    /**
     * The box the obstacle sweeps over its whole path (load parameters 0,
     * 1 and 2), enlarged by @p margin on every side. The obstacle is left
     * at the start of the path.
     */
    template <int dim>
    BoundingBox<dim>
    swept_box(geometry::Obstacle<dim>           &obstacle,
              const geometry::ObstaclePath<dim> &path,
              const double                       margin);

    /**
     * The nominal cut area: in 2D the depth of cut times the sample width;
     * in 3D the cross-section of the cutter below the original surface,
     * chamfer included, the integral over the height h above the lowest
     * point of the cutter's width there (0 for other obstacles).
     */
    template <int dim>
    double
    nominal_cut_area(const RunParameters &p);

    /**
     * The steady part of the cut of @p path (postprocess::CutSpan): the
     * PDC cutter is engaged once its lowest point, moving along the cut
     * direction, has crossed the sample's front face x = 0 (at once if it
     * starts over the sample, and for other obstacles); the steady motion
     * ends @p stop_distance (m) before the end of the cut.
     */
    template <int dim>
    postprocess::CutSpan
    cut_span(const RunParameters               &p,
             const geometry::ObstaclePath<dim> &path,
             const double                       stop_distance);

    /**
     * The volume of the cells @p model's run eroded (all ranks; not a
     * pre-cut groove's, flagged 3) that lies below the
     * height @p floor (m; the nominal groove floor is y = -depth of cut),
     * m^3 (m^2 in 2D): of each cell the share of its volume under the
     * plane, taken from the height of its vertices (exact for the mesh's
     * cells with horizontal top and bottom faces). In 3D the plane is the
     * cutter's lowest point, so this is the over-cut below it only.
     */
    template <int dim>
    double
    eroded_volume_below(const FEModel<dim> &model, const double floor);

    /** Cutting, normal and lateral force on the obstacle, N. */
    struct ObstacleForces
    {
      double cutting = 0, normal = 0, lateral = 0;
    };

    /**
     * The components of @p force, the force the obstacle exerts on the
     * rock summed over all ranks (per unit width in 2D): Fc along the cut
     * direction of @p path, Fn downwards and Fl lateral (3D), in 2D times
     * the sample width of @p p.
     */
    template <int dim>
    ObstacleForces
    force_components(const Tensor<1, dim>              &force,
                     const geometry::ObstaclePath<dim> &path,
                     const RunParameters               &p);

    /**
     * Set the load parameter @p t of @p record and the obstacle's position
     * there on @p path: x of the lowest point, cut distance and depth.
     */
    template <int dim>
    void
    set_position(postprocess::StepRecord           &record,
                 const geometry::ObstaclePath<dim> &path,
                 const double                       t);
  } // namespace solver
} // namespace rockcut

#endif
