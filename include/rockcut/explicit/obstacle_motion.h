// The prescribed motion of the obstacle in an explicit run: the path of
// the quasi-static load parameter traversed at the cutter speed with
// smooth ramps.
#ifndef rockcut_explicit_obstacle_motion_h
#define rockcut_explicit_obstacle_motion_h

#include <rockcut/geometry/obstacle_setup.h>

#include <vector>

namespace rockcut
{
  namespace explicit_dynamics
  {
    using namespace dealii;

    /**
     * The obstacle follows geometry::ObstaclePath: the indentation (load
     * parameter 0 to 1) and then the cut (1 to 2), each phase at speed V,
     * started from and brought back to rest with a smooth ramp of duration
     * T_r: the speed is V r(t/T_r) with r(x) = 3x^2 - 2x^3 (continuous
     * acceleration), so a phase of length D takes D/V + T_r (a phase
     * shorter than V T_r uses the ramp time D/V). Without geostatic
     * initial stress a pressure phase of duration T_r comes first, in
     * which the confining pressure rises with the same ramp (load
     * parameter 0 throughout, as the quasi-static run's first step).
     */
    template <int dim>
    class ObstacleMotion
    {
    public:
      /**
       * The motion along @p path at @p speed (m/s) with ramp @p ramp (s);
       * with @p from_depth the indentation is left out and the obstacle
       * starts at the depth (load parameter 1), as in a pre-cut groove.
       */
      ObstacleMotion(const geometry::ObstaclePath<dim> &path,
                     const double                       speed,
                     const double                       ramp,
                     const bool                         pressure_phase,
                     const bool                         from_depth = false);

      /** The load parameter (0-1 indentation, 1-2 cut) at time @p t. */
      double
      load_parameter(const double t) const;

      /** The obstacle's translation at time @p t. */
      Tensor<1, dim>
      translation(const double t) const
      {
        return path.translation(load_parameter(t));
      }

      /** The factor of the confining pressure at @p t (0 to 1). */
      double
      pressure_factor(const double t) const;

      /** When the motion ends, s. */
      double
      end_time() const
      {
        return phases.empty() ? 0 : phases.back().end;
      }

      /**
       * The distance the obstacle covers in the final ramp of the cut
       * phase (its stop), m; 0 without a cut phase or when the cut is too
       * short to reach full speed (its ramps then span the whole cut).
       */
      double
      stop_distance() const;

      /** The path. */
      const geometry::ObstaclePath<dim> &
      obstacle_path() const
      {
        return path;
      }

    private:
      /** One phase: its time span, length, ramp and load parameters. */
      struct Phase
      {
        double start = 0, end = 0, length = 0, ramp = 0;
        double from = 0, to = 0;
      };

      /** The fraction of a phase's length covered at time @p t in it. */
      double
      covered(const Phase &phase, const double t) const;

      geometry::ObstaclePath<dim> path;
      double                      speed;
      double                      ramp;
      bool                        pressure_phase;
      /** The load parameter before the first phase (1: from the depth). */
      double             initial_load;
      std::vector<Phase> phases;
    };

    /** The smooth ramp r(x) = 3x^2 - 2x^3, 0 below 0 and 1 above 1. */
    double
    smooth_ramp(const double x);
  } // namespace explicit_dynamics
} // namespace rockcut

#endif
