// Screen reports, metrics and self-checks of an explicit run.
#ifndef rockcut_explicit_explicit_report_h
#define rockcut_explicit_explicit_report_h

#include <deal.II/base/conditional_ostream.h>

#include <rockcut/explicit/explicit_run.h>

#include <vector>

namespace rockcut
{
  namespace explicit_dynamics
  {
    /** The integrator's time step, mass scaling and duration (rank 0). */
    template <int dim>
    void
    print_explicit_header(ConditionalOStream          &out,
                          const RunParameters         &parameters,
                          const ExplicitDynamics<dim> &dynamics,
                          const ObstacleMotion<dim>   &motion);

    /** The progress line of a record. */
    void
    print_explicit_record(ConditionalOStream            &out,
                          const RunParameters           &parameters,
                          const postprocess::StepRecord &record,
                          const ExplicitRecord          &explicit_record);

    /**
     * Add the explicit run's figures to @p result.metrics (summary.json):
     * the energy balance error at the end and its largest value over the
     * steady window, the largest kinetic-to-internal energy ratio over the
     * window, the contact duty (the fraction of the window's time steps
     * with the obstacle in contact), the final energies, the time steps and
     * the mass scaling; and its checks to @p result.checks: the
     * quasi-static acceptance (kinetic energy below 5 % of the internal
     * energy over the window) and the energy balance (closed within 2 %
     * of the external work).
     */
    void
    add_explicit_results(const RunParameters               &parameters,
                         const std::vector<ExplicitRecord> &records,
                         const MassScalingReport           &mass_scaling,
                         solver::RunResult                 &result);

    /**
     * Add to @p result.metrics, for each cause of removal of @p erosion
     * (open cracks, the distortion limit, the shape limits), the cells it
     * removed and the volume-weighted mean pressure they carried when they
     * went (MPa; only for a cause that removed cells).
     */
    template <int dim>
    void
    add_removal_metrics(const solver::Erosion<dim> &erosion,
                        solver::RunResult          &result);

    /** The explicit figures of @p result (rank 0). */
    void
    print_explicit_results(ConditionalOStream      &out,
                           const RunParameters     &parameters,
                           const solver::RunResult &result);

    /** The value of metric @p key of @p result (NaN if absent). */
    double
    metric(const solver::RunResult &result, const std::string &key);
  } // namespace explicit_dynamics
} // namespace rockcut

#endif
