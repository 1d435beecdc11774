#include <rockcut/explicit/obstacle_motion.h>

#include <algorithm>

namespace rockcut
{
  namespace explicit_dynamics
  {
    double
    smooth_ramp(const double x)
    {
      const double y = std::clamp(x, 0.0, 1.0);
      return y * y * (3 - 2 * y);
    }

    namespace
    {
      /** The integral of smooth_ramp from 0 to x in [0, 1]. */
      double
      ramp_integral(const double x)
      {
        const double y = std::clamp(x, 0.0, 1.0);
        return y * y * y * (1 - 0.5 * y);
      }
    } // namespace

    template <int dim>
    ObstacleMotion<dim>::ObstacleMotion(const geometry::ObstaclePath<dim> &path,
                                        const double speed,
                                        const double ramp,
                                        const bool   pressure_phase,
                                        const bool   from_depth)
      : path(path)
      , speed(speed)
      , ramp(ramp)
      , pressure_phase(pressure_phase)
      , initial_load(from_depth ? 1.0 : 0.0)
    {
      double t = pressure_phase ? ramp : 0.0;
      for (const auto &[length, from] : {std::make_pair(path.depth(), 0.0),
                                         std::make_pair(path.length(), 1.0)})
        {
          if (length <= 0 || from < initial_load)
            continue;
          Phase phase;
          phase.start  = t;
          phase.length = length;
          phase.ramp   = std::min(ramp, length / speed);
          phase.end    = t + length / speed + phase.ramp;
          phase.from   = from;
          phase.to     = from + 1;
          phases.push_back(phase);
          t = phase.end;
        }
    }

    template <int dim>
    double
    ObstacleMotion<dim>::covered(const Phase &phase, const double t) const
    {
      const double tau = t - phase.start;
      const double T   = phase.end - phase.start;
      if (tau <= 0)
        return 0;
      if (tau >= T)
        return 1;
      const double r = phase.ramp;
      if (r <= 0)
        return speed * tau / phase.length;
      // Distance: V r R(tau/r) up to the ramp, then V (tau - r/2) at full
      // speed, and L - V r R((T - tau)/r) in the final ramp.
      double distance;
      if (tau < r)
        distance = speed * r * ramp_integral(tau / r);
      else if (tau <= T - r)
        distance = speed * (tau - 0.5 * r);
      else
        distance = phase.length - speed * r * ramp_integral((T - tau) / r);
      return std::clamp(distance / phase.length, 0.0, 1.0);
    }

    template <int dim>
    double
    ObstacleMotion<dim>::load_parameter(const double t) const
    {
      double load = initial_load;
      for (const Phase &phase : phases)
        if (t >= phase.start)
          load = phase.from + covered(phase, t) * (phase.to - phase.from);
      return load;
    }

    template <int dim>
    double
    ObstacleMotion<dim>::stop_distance() const
    {
      // A cut too short for its ramps has no steady part to keep apart.
      if (phases.empty() || phases.back().from != 1.0 ||
          phases.back().ramp < ramp)
        return 0;
      return speed * phases.back().ramp * ramp_integral(1.0);
    }

    template <int dim>
    double
    ObstacleMotion<dim>::pressure_factor(const double t) const
    {
      return pressure_phase && ramp > 0 ? smooth_ramp(t / ramp) : 1.0;
    }

    template class ObstacleMotion<2>;
    template class ObstacleMotion<3>;
  } // namespace explicit_dynamics
} // namespace rockcut
