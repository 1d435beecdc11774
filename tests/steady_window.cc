// The steady window of a cut (postprocess::steady_window with the cut's
// span from solver::cut_span and ObstacleMotion::stop_distance), on
// synthetic force records whose means are known in closed form. Checks:
//  - a cut whose forces ramp up over the entry, sit at Fc0 and Fn0 with a
//    zero-mean ripple of whole periods and decay over the stop: the
//    window starts at the first record at or after the full engagement
//    and ends at the last one before the stop, its mean forces are Fc0
//    and Fn0 and its MSE Fc0 / A with the cut area A (1e-12), and it is
//    steady;
//  - the same cut with a 30 % rise over the window is flagged not steady
//    and its means are those of the rise (1e-12);
//  - a prescribed start fraction starts there and still ends at the stop;
//  - a cut engaged over fewer than 4 records gets its second half, flagged
//    not steady;
//  - cut_span: a PDC cutter that starts 1 mm in front of the sample is
//    engaged after 1 mm, one that starts over it at once, a flat punch at
//    once; the span ends the stop distance before the cut's end;
//  - ObstacleMotion::stop_distance() is V T_r / 2, and the load parameter
//    at the start of the final ramp is the cut's end minus it; a cut too
//    short to reach full speed has none.
#include <rockcut/explicit/obstacle_motion.h>
#include <rockcut/postprocess/results.h>
#include <rockcut/solver/cut_metrics.h>

#include <cmath>

#include "rockcut_tests.h"

using namespace rockcut;
using namespace dealii;

namespace
{
  const double mm         = 1e-3;
  const double cut_length = 6 * mm, engaged = 1 * mm, stop = 0.25 * mm;
  const double Fc0 = 5000, Fn0 = 3000, area = 1.27 * mm * 12 * mm;

  /**
   * Records every 0.01 mm of a cut: entry ramp to the engagement, then
   * Fc0 (1 + a sin) + rise, Fn0 the same (4 whole ripple periods), and a decay
   * over the stop.
   */
  std::vector<postprocess::StepRecord>
  records(const double rise, const double ds = 0.01 * mm)
  {
    std::vector<postprocess::StepRecord> steps;
    const unsigned int                   n = std::lround(cut_length / ds);
    const double period                    = (cut_length - stop - engaged) / 4;
    for (unsigned int k = 0; k <= n; ++k)
      {
        postprocess::StepRecord r;
        r.step         = k;
        r.cut_distance = k * ds;
        r.time         = 1 + r.cut_distance / cut_length;
        const double s = r.cut_distance;
        double       f = 1;
        if (s < engaged - 1e-3 * ds)
          f = s / engaged;
        else if (s > cut_length - stop + 1e-3 * ds)
          f = 0.2;
        else
          f = 1 + 0.3 * std::sin(2 * M_PI * (s - engaged) / period) +
              rise * (s - engaged) / (cut_length - stop - engaged);
        r.cutting_force = r.cutting_force_relaxed = Fc0 * f;
        r.normal_force = r.normal_force_relaxed = Fn0 * f;
        r.eroded_volume = area * std::max(0.0, s - engaged);
        steps.push_back(r);
      }
    return steps;
  }

  /** The span of the synthetic cut: engaged at 1 mm, stopping at 5.75. */
  postprocess::CutSpan
  synthetic_span()
  {
    postprocess::CutSpan span;
    span.engaged = engaged;
    span.end     = cut_length - stop;
    return span;
  }

  void
  check_automatic(rockcut_tests::Log &log)
  {
    const postprocess::CutSpan span = synthetic_span();
    const auto                 w =
      postprocess::steady_window(records(0), cut_length, -1, area, span);
    log.check_relative("automatic window: start at the engagement",
                       w.start,
                       engaged,
                       1e-9);
    log.check_relative("automatic window: end at the stop",
                       w.end,
                       cut_length - stop,
                       1e-9);
    log.check_relative("automatic window: mean Fc", w.cutting_force, Fc0, 1e-9);
    log.check_relative("automatic window: mean Fn", w.normal_force, Fn0, 1e-9);
    log.check_relative("automatic window: MSE = Fc0 / A",
                       w.mse,
                       Fc0 / area,
                       1e-9);
    log.check("automatic window: steady", w.steady, "the halves agree");
    // A rise of 30 % over the window: the mean rises by 15 %, the halves
    // differ by about 15 %.
    const auto r =
      postprocess::steady_window(records(0.3), cut_length, -1, area, span);
    log.check("rising cut: not steady", !r.steady, "the halves differ");
    log.check_relative("rising cut: mean Fc",
                       r.cutting_force,
                       1.15 * Fc0,
                       1e-9);
  }

  void
  check_prescribed_and_short(rockcut_tests::Log &log)
  {
    postprocess::CutSpan span = synthetic_span();
    const auto           w =
      postprocess::steady_window(records(0), cut_length, 0.5, area, span);
    log.check_relative("prescribed start 0.5: start", w.start, 3 * mm, 1e-9);
    log.check_relative("prescribed start 0.5: end at the stop",
                       w.end,
                       cut_length - stop,
                       1e-9);
    // Engaged over 3 records only (records every 1 mm, engaged at 4.5 mm).
    span.engaged = 4.5 * mm;
    const auto s = postprocess::steady_window(
      records(0, 1 * mm), cut_length, -1, area, span);
    log.check("short engagement: not steady", !s.steady, "flagged");
    log.check_relative("short engagement: second half", s.start, 3 * mm, 1e-9);
  }

  void
  check_span(rockcut_tests::Log &log)
  {
    RunParameters p;
    p.dimension     = 2;
    p.obstacle.type = geometry::ObstacleType::pdc_cutter;
    const Tensor<1, 2> along_x({1.0, 0.0});
    const auto         path_for = [&](const double x0) {
      return geometry::ObstaclePath<2>(Point<2>(x0, 0),
                                       1.27 * mm,
                                       along_x,
                                       cut_length);
    };
    auto span = solver::cut_span<2>(p, path_for(-1 * mm), stop);
    log.check_relative("cut_span: engaged 1 mm in",
                       span.engaged,
                       1 * mm,
                       1e-12);
    log.check_relative("cut_span: end", span.end, cut_length - stop, 1e-12);
    span = solver::cut_span<2>(p, path_for(5 * mm), stop);
    log.check("cut_span: starting over the sample, engaged at once",
              span.engaged == 0,
              "0");
    p.obstacle.type = geometry::ObstacleType::flat_punch;
    span            = solver::cut_span<2>(p, path_for(-1 * mm), stop);
    log.check("cut_span: a flat punch, engaged at once",
              span.engaged == 0,
              "0");

    const double                               V = 1, ramp = 5e-4;
    const explicit_dynamics::ObstacleMotion<2> motion(path_for(-1 * mm),
                                                      V,
                                                      ramp,
                                                      false);
    log.check_relative("stop distance = V T_r / 2",
                       motion.stop_distance(),
                       0.5 * V * ramp,
                       1e-12);
    const double load = motion.load_parameter(motion.end_time() - ramp);
    log.check_relative("load parameter at the stop ramp's start",
                       (load - 1) * cut_length,
                       cut_length - motion.stop_distance(),
                       1e-9);
    // A 0.1 mm cut never reaches full speed within its 0.5 mm of ramps.
    const explicit_dynamics::ObstacleMotion<2> short_motion(
      geometry::ObstaclePath<2>(
        Point<2>(5 * mm, 0), 0.5 * mm, along_x, 0.1 * mm),
      V,
      ramp,
      false);
    log.check("a cut shorter than its ramps: no stop distance",
              short_motion.stop_distance() == 0,
              "0");
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log                       log;
  check_automatic(log);
  check_prescribed_and_short(log);
  check_span(log);
  return log.exit_code();
}
