// The mass-scaling comparison of a parametric study
// (study::compare_mass_scaling), on synthetic case results whose changes
// are known in closed form. Checks:
//  - one geometry at the multiples 35, 17.5 and 8.75 gives two pairs, in
//    order, with the MSE, Fc and Fn changes b/a - 1 and their standard
//    errors (b/a) sqrt((e_a/a)^2 + (e_b/b)^2) (1e-12);
//  - the verdicts: a change of -30 % +- 1.4 % is "not converged", -3 % +- 1.5 %
//    "converged" and +9 % +- 2.2 % "undecided" at a tolerance of 10 %;
//  - no pair across two geometries, two pressures, a rising multiple, or
//    a case that failed its self-checks;
//  - mass_scaling.csv holds a row per pair with the multiples, the damping
//    shares and the verdict.
#include <rockcut/study/mass_scaling_convergence.h>

#include <cmath>

#include "rockcut_tests.h"

using namespace rockcut;
using namespace dealii;

namespace
{
  /** A case at @p factor with MSE @p mse +- @p error (Pa), Fc, Fn alike. */
  study::CaseResult
  make_case(const double factor,
            const double mse,
            const double error,
            const double chamfer  = 0.016 * 0.0254,
            const double pressure = 20.7e6)
  {
    study::CaseResult r;
    r.configuration.chamfer_size        = chamfer;
    r.configuration.back_rake_angle     = 20 * M_PI / 180;
    r.configuration.groove_levels       = 3;
    r.configuration.confining_pressure  = pressure;
    r.configuration.mass_scaling_factor = factor;
    r.mse                               = mse;
    r.mse_error                         = error;
    r.mse_nominal                       = 1.2 * mse;
    r.cutting_force                     = mse * 1e-4;
    r.cutting_force_error               = error * 1e-4;
    r.normal_force                      = 0.6 * mse * 1e-4;
    r.normal_force_error                = 0.6 * error * 1e-4;
    r.n_placements                      = 4;
    r.damping_share                     = 0.006 * factor;
    return r;
  }

  /** The closed-form change and error from a to b. */
  std::pair<double, double>
  change(const double a, const double ea, const double b, const double eb)
  {
    return {b / a - 1,
            b / a * std::sqrt(ea * ea / (a * a) + eb * eb / (b * b))};
  }

  void
  check_pairs(rockcut_tests::Log &log)
  {
    // 300 -> 210 MPa: -30 % with errors of 1.41 % of each; 210 -> 203.7:
    // -3 %; and 9 % undecided on the second geometry.
    const double                   a = 300e6, b = 210e6, c = 203.7e6;
    std::vector<study::CaseResult> results = {
      make_case(35, a, 0.0141 * a),
      make_case(17.5, b, 0.0141 * b),
      make_case(8.75, c, 0.005 * c),
      make_case(35, 100e6, 1.4e6, 0),
      make_case(17.5, 109e6, 1.54e6, 0)};
    const auto pairs = study::compare_mass_scaling(results, 0.1);
    log.check("three pairs, in order",
              pairs.size() == 3 &&
                pairs[0].lighter.configuration.mass_scaling_factor == 17.5 &&
                pairs[1].heavier.configuration.mass_scaling_factor == 17.5 &&
                pairs[2].heavier.configuration.chamfer_size == 0);
    if (pairs.size() != 3)
      return;
    const auto ab = change(a, 0.0141 * a, b, 0.0141 * b);
    const auto bc = change(b, 0.0141 * b, c, 0.005 * c);
    log.check_relative("35 -> 17.5: MSE change",
                       pairs[0].mse.first,
                       ab.first,
                       1e-12);
    log.check_relative("35 -> 17.5: its standard error",
                       pairs[0].mse.second,
                       ab.second,
                       1e-12);
    log.check_relative("35 -> 17.5: Fc change",
                       pairs[0].cutting_force.first,
                       ab.first,
                       1e-12);
    log.check_relative("35 -> 17.5: Fn error",
                       pairs[0].normal_force.second,
                       ab.second,
                       1e-12);
    log.check_relative("35 -> 17.5: nominal MSE change",
                       pairs[0].mse_nominal.first,
                       ab.first,
                       1e-12);
    log.check_relative("17.5 -> 8.75: MSE change",
                       pairs[1].mse.first,
                       bc.first,
                       1e-12);
    log.check_relative("17.5 -> 8.75: its standard error",
                       pairs[1].mse.second,
                       bc.second,
                       1e-12);
    log.check("-30 % +- 1.4 %: not converged",
              pairs[0].verdict == "not converged",
              pairs[0].verdict);
    log.check("-3 % +- 1.5 %: converged",
              pairs[1].verdict == "converged",
              pairs[1].verdict);
    log.check("+9 % +- 2.2 %: undecided",
              pairs[2].verdict == "undecided",
              pairs[2].verdict);

    study::write_mass_scaling_csv("mass_scaling.csv", pairs);
    const auto rows = rockcut_tests::read_csv("mass_scaling.csv");
    log.check("mass_scaling.csv: a header and three rows of 19 columns",
              rows.size() == 4 && rows[1].size() == 19 && rows[3].size() == 19);
    if (rows.size() == 4 && rows[1].size() == 19)
      log.check("mass_scaling.csv: multiples, damping shares and verdict",
                std::stod(rows[1][4]) == 35 && std::stod(rows[1][5]) == 17.5 &&
                  std::abs(std::stod(rows[1][16]) - 0.21) < 1e-12 &&
                  std::abs(std::stod(rows[1][17]) - 0.105) < 1e-12 &&
                  rows[1][18] == "not converged");
  }

  void
  check_no_pairs(rockcut_tests::Log &log)
  {
    const std::vector<study::CaseResult> other_pressure = {
      make_case(35, 300e6, 1e6),
      make_case(17.5, 200e6, 1e6, 0.016 * 0.0254, 0)};
    log.check("no pair across two pressures",
              study::compare_mass_scaling(other_pressure, 0.1).empty());
    const std::vector<study::CaseResult> rising = {make_case(17.5, 300e6, 1e6),
                                                   make_case(35, 200e6, 1e6)};
    log.check("no pair for a rising multiple",
              study::compare_mass_scaling(rising, 0.1).empty());
    std::vector<study::CaseResult> failed = {make_case(35, 300e6, 1e6),
                                             make_case(17.5, 200e6, 1e6)};
    failed[1].status                      = "self-check failed";
    log.check("no pair with a case that failed its self-checks",
              study::compare_mass_scaling(failed, 0.1).empty());
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log                       log;
  check_pairs(log);
  check_no_pairs(log);
  return log.exit_code();
}
