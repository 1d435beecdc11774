// The confining pressure as a study variable ('Parametric study/Confining
// pressures') on 2 ranks.
//  - The closed forms: CorrespondingStates takes the UCS from the end of the
//    hardening table (converted from a cohesion by 2 cos phi/(1 - sin phi))
//    and K_p = (1 + sin phi)/(1 - sin phi); for a Drucker-Prager cone with
//    no match its K_p puts the triaxial peak sigma_1 = UCS + K_p sigma_3 on
//    the cone, checked by evaluating the cone there.
//  - pressure_rows() on made-up results: groups by geometry and level,
//    sorts by the pressure, anchors at the lowest pressure that converged
//    with an MSE (a failed 0 psi case moves the anchor up), and gives the
//    bound E(p0) (1 + (K_p - 1) p/UCS)/(1 + (K_p - 1) p0/UCS) and the
//    ratio measured/bound, recomputed here.
//  - The case list: pairs of chamfers and back-rakes times the pressures
//    times the groove levels, in that nesting; compare_levels() pairs only
//    cases at the same pressure.
//  - A study on a shrunk cut (a 4 x 2 mm sample of 0.25 mm groove cells, a
//    1 mm cut in 8 steps; no tension damage and no softening, and cells
//    removed by the distortion limit, quasi-static, so that the cheap cut
//    converges and
//    removes rock, giving an MSE: the test asserts the study's machinery,
//    not the cut's physics) at 1000, 0 and 3000 psi (in that order) with 2
//    mesh placements: each run's parameters hold its case's pressure and
//    the geostatic stress -p I, each placement's summary.json holds its case's
//    pressure, study.csv and placements.csv end with the pressure column,
//    pressure.csv holds the three cases sorted by pressure, with the UCS,
//    K_p, bound and ratio of the closed form evaluated here from the
//    material of the run and the MSEs of study.csv, and the figure is made
//    when gnuplot is installed.
#include <rockcut/material/yield_surface.h>
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/study/objectivity.h>
#include <rockcut/study/parametric_study.h>
#include <rockcut/study/pressure_study.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "rockcut_tests.h"

using namespace rockcut;

namespace
{
  const double psi = 6894.757293168361;

  /** K_p of a friction angle in degrees, the closed form. */
  double
  passive(const double phi_deg)
  {
    const double s = std::sin(phi_deg * M_PI / 180);
    return (1 + s) / (1 - s);
  }

  /** A material with the given yield entries, the rest the defaults. */
  material::MaterialParameters
  material_with(const std::string &yield, const std::string &table)
  {
    return read_run_parameters_from_string(
             "subsection Material\n subsection Yield\n" + yield +
             " end\n subsection Hardening\n  set Table = " + table +
             "\n end\n subsection Softening\n  set Enable softening = "
             "false\n end\nend\n")
      .material;
  }

  void
  check_closed_forms(rockcut_tests::Log &log)
  {
    const auto mc = study::CorrespondingStates::from_material(
      material_with("  set Friction angle = 37 deg\n",
                    "0 : 57 MPa, 0.004 : 114 MPa"));
    log.check_relative("UCS = the table's last strength", mc.ucs, 114e6, 1e-12);
    log.check_relative("K_p = (1 + sin 37)/(1 - sin 37)",
                       mc.passive_coefficient,
                       passive(37),
                       1e-12);
    log.check_relative("bound factor at 3000 psi from 0",
                       mc.factor(3000 * psi, 0),
                       1 + (passive(37) - 1) * 3000 * psi / 114e6,
                       1e-12);
    log.check_relative("bound factor from 1000 to 3000 psi",
                       mc.factor(3000 * psi, 1000 * psi),
                       (114e6 + (passive(37) - 1) * 3000 * psi) /
                         (114e6 + (passive(37) - 1) * 1000 * psi),
                       1e-12);
    const auto cohesion = study::CorrespondingStates::from_material(
      material_with("  set Friction angle = 30 deg\n  set Strength input = "
                    "cohesion\n",
                    "0 : 20 MPa, 0.01 : 30 MPa"));
    log.check_relative("UCS from a cohesion of 30 MPa at 30 deg",
                       cohesion.ucs,
                       30e6 * 2 * std::cos(M_PI / 6) / (1 - 0.5),
                       1e-12);
    const auto dp = study::CorrespondingStates::from_material(
      material_with("  set Surface = drucker prager\n  set Cone match = "
                    "none\n  set Friction angle = 40 deg\n  set Dilation "
                    "angle = 10 deg\n",
                    "0 : 100 MPa"));
    // The cone q - p tan(beta) - (1 - tan(beta)/3) sigma_c at the peak
    // sigma_1 = UCS + K_p sigma_3, sigma_3 = 20 MPa (compression positive).
    const double t = std::tan(40 * M_PI / 180), s3 = 20e6;
    const double s1 = dp.ucs + dp.passive_coefficient * s3;
    log.check_below("Drucker-Prager (no match): the peak lies on the cone",
                    std::abs((s1 - s3) - (s1 + 2 * s3) / 3 * t -
                             (1 - t / 3) * dp.ucs) /
                      dp.ucs,
                    1e-12);
  }

  study::CaseResult
  made_up(const double       chamfer,
          const double       pressure,
          const double       mse,
          const std::string &status = "ok")
  {
    study::CaseResult r;
    r.configuration = {chamfer, 20 * M_PI / 180, 3, pressure};
    r.mse           = mse;
    r.mse_error     = 0.1 * mse;
    r.n_placements  = 4;
    r.status        = status;
    return r;
  }

  void
  check_rows(rockcut_tests::Log &log)
  {
    study::CorrespondingStates states;
    states.ucs                 = 100e6;
    states.passive_coefficient = 3;
    // Geometry a at 2000, 0 (failed) and 1000 psi; geometry b at 0, 3000.
    const std::vector<study::CaseResult> results = {
      made_up(1e-4, 2000 * psi, 60e6),
      made_up(0, 0, 40e6),
      made_up(1e-4, 0, 30e6, "not converged"),
      made_up(1e-4, 1000 * psi, 50e6),
      made_up(0, 3000 * psi, 90e6)};
    const auto rows = study::pressure_rows(results, states);
    log.check("rows: one per case", rows.size() == 5);
    if (rows.size() != 5)
      return;
    const auto p = [&](const unsigned int i) {
      return rows[i].result.configuration.confining_pressure / psi;
    };
    log.check("rows: geometry a first, sorted 0, 1000, 2000 psi; then b",
              rows[0].result.configuration.chamfer_size == 1e-4 && p(0) == 0 &&
                std::abs(p(1) - 1000) < 1e-9 && std::abs(p(2) - 2000) < 1e-9 &&
                rows[3].result.configuration.chamfer_size == 0 && p(3) == 0 &&
                std::abs(p(4) - 3000) < 1e-9);
    log.check("rows: the failed 0 psi case anchors nothing (1000 psi does)",
              std::abs(rows[0].anchor_pressure - 1000 * psi) < 1e-6 &&
                std::isnan(rows[0].ratio));
    // Own evaluation: E(p0) (1 + 2 p/100 MPa)/(1 + 2 p0/100 MPa).
    const double bound_a =
      50e6 * (1 + 2 * 2000 * psi / 100e6) / (1 + 2 * 1000 * psi / 100e6);
    log.check_relative("rows: bound at 2000 psi from 1000 psi",
                       rows[2].bound,
                       bound_a,
                       1e-12);
    log.check_relative("rows: ratio at 2000 psi",
                       rows[2].ratio,
                       60e6 / bound_a,
                       1e-12);
    log.check_relative("rows: ratio error (both 10 %)",
                       rows[2].ratio_error,
                       60e6 / bound_a * std::sqrt(0.02),
                       1e-12);
    log.check("rows: the anchor's ratio is 1 with no error",
              rows[1].ratio == 1 && rows[1].ratio_error == 0 &&
                rows[3].ratio == 1);
    log.check_relative("rows: bound of b at 3000 psi",
                       rows[4].bound,
                       40e6 * (1 + 2 * 3000 * psi / 100e6),
                       1e-12);
  }

  void
  check_case_list(rockcut_tests::Log &log)
  {
    study::ParametricStudyParameters s;
    s.chamfer_sizes       = {0, 1e-4};
    s.back_rake_angles    = {0.1, 0.2};
    s.case_list           = study::CaseList::pairs;
    s.confining_pressures = {0, 1e6, 2e6};
    s.groove_levels       = {2, 3};
    const auto cases      = s.cases(1, 5e6);
    // Pair i, pressure j, level k is case 6 i + 2 j + k.
    bool order = cases.size() == 12;
    for (unsigned int n = 0; order && n < 12; ++n)
      order = cases[n].chamfer_size == s.chamfer_sizes[n / 6] &&
              cases[n].back_rake_angle == s.back_rake_angles[n / 6] &&
              cases[n].confining_pressure == s.confining_pressures[n / 2 % 3] &&
              cases[n].groove_levels == s.groove_levels[n % 2];
    log.check("pairs x pressures x levels: 12 cases in that nesting", order);
    s.confining_pressures.clear();
    s.groove_levels.clear();
    const auto base = s.cases(1, 5e6);
    log.check("no pressure list: the base pressure",
              base.size() == 2 && base[0].confining_pressure == 5e6 &&
                base[1].confining_pressure == 5e6 &&
                base[1].groove_levels == 1);
    // Levels 2 and 3 at one pressure pair; level 3 at another does not.
    std::vector<study::CaseResult> results = {made_up(0, 0, 1e6),
                                              made_up(0, 0, 1e6),
                                              made_up(0, 1e6, 1e6)};
    results[0].configuration.groove_levels = 2;
    results[2].configuration.groove_levels = 4;
    const auto pairs = study::compare_levels(results, 0.1);
    log.check("objectivity pairs only cases at the same pressure",
              pairs.size() == 1 &&
                pairs[0].fine.configuration.groove_levels == 3);
  }

  std::string
  study_prm()
  {
    return "include " SOURCE_DIR "/../prm/paper_fem_2d.prm\n"
           R"(
set Simulation type = parametric study
subsection Rock sample
  set Length           = 4 mm
  set Height           = 2 mm
  set Coarse cell size = 0.5 mm
end
subsection Mesh refinement
  set Groove refinement levels = 1
  set Band depth margin        = 0.5 mm
  set Band margin              = 0.5 mm
  set Floor refinement levels  = 0
end
subsection Cutter
  set Depth of cut     = 0.5 mm
  set Initial position = -0.5 mm
  set Cut length       = 1 mm
end
)" + rockcut_tests::smooth_rock() +
           R"(
subsection Erosion
  set Distortion limit = 0.05
end
subsection Solver
  set Time integration = quasi-static
  subsection Explicit
    # The shipped file's crushed particles need the explicit engine.
    set Crushed particles = false
  end
end
subsection Loading
  set Cut steps = 8
end
subsection Parametric study
  set Chamfer sizes       = 0.016 in
  set Back rake angles    = 20 deg
  set Confining pressures = 1000 psi, 0 psi, 3000 psi
  set Mesh placements     = 2
  set Ranks per case      = 1
end
subsection Output
  set Output directory     = pressures
  set Existing directory   = overwrite
  set Visualization format = none
  set Screen output        = test
end
)";
  }

  /** The number after "key": in a summary.json (NaN if missing). */
  double
  json_number(const std::string &filename, const std::string &key)
  {
    const std::string text = rockcut_tests::read_file(filename);
    const auto        at   = text.find("\"" + key + "\":");
    return at == std::string::npos ?
             std::nan("") :
             std::stod(text.substr(at + key.size() + 3));
  }
} // namespace

namespace
{
  /**
   * The runs of the study: each case's cutting run has its pressure, and
   * its geostatic initial stress is -p I.
   */
  void
  check_case_parameters(rockcut_tests::Log &log, const RunParameters &base)
  {
    const auto cases = base.study.cases(base.refinement.groove_levels,
                                        base.boundary.confining_pressure);
    bool       ok    = cases.size() == 3;
    for (const auto &c : cases)
      {
        const RunParameters p = study::case_parameters(base, c, 1, 2, "");
        const auto          s = p.boundary.initial_stress();
        ok = ok && p.boundary.confining_pressure == c.confining_pressure &&
             std::abs(s[0][0] + c.confining_pressure) <= 1e-9 &&
             std::abs(s[1][1] + c.confining_pressure) <= 1e-9 &&
             std::abs(s[2][2] + c.confining_pressure) <= 1e-9 && s[0][1] == 0 &&
             p.boundary.geostatic_initial_stress;
      }
    log.check("each run has its case's pressure and initial stress -p I",
              ok && cases[0].confining_pressure == 1000 * psi &&
                cases[1].confining_pressure == 0 &&
                cases[2].confining_pressure == 3000 * psi);
  }

  /** study.csv and placements.csv: the pressure column of every row. */
  void
  check_tables(rockcut_tests::Log &log, const std::vector<double> &pressures)
  {
    const auto rows = rockcut_tests::read_csv("pressures/study.csv");
    bool       ok   = rows.size() == 4 && rows[0].size() == 20 &&
              rows[0][17] == "confining_pressure_Pa";
    for (unsigned int i = 0; ok && i < 3; ++i)
      ok = rows[i + 1].size() == 20 &&
           std::abs(std::stod(rows[i + 1][17]) - pressures[i]) <=
             1e-6 * pressures[i];
    log.check("study.csv: 20 columns, the 18th each case's pressure", ok);
    const auto runs = rockcut_tests::read_csv("pressures/placements.csv");
    ok              = runs.size() == 7 && runs[0].size() == 17 &&
         runs[0][14] == "confining_pressure_Pa";
    for (unsigned int j = 0; ok && j < 6; ++j)
      ok = runs[j + 1].size() == 17 &&
           std::abs(std::stod(runs[j + 1][14]) - pressures[j / 2]) <=
             1e-6 * pressures[j / 2];
    log.check("placements.csv: 17 columns, the 15th each run's pressure", ok);
    bool summaries = true;
    for (unsigned int j = 0; j < 6; ++j)
      summaries =
        summaries &&
        std::abs(json_number("pressures/case_0" + std::to_string(j / 2) + "_p" +
                               std::to_string(j % 2) + "/summary.json",
                             "confining_pressure_Pa") -
                 pressures[j / 2]) <= 1e-6 * pressures[j / 2];
    log.check("every placement's summary.json holds its case's pressure",
              summaries);
  }

  /** pressure.csv against the closed form and study.csv. */
  void
  check_pressure_csv(rockcut_tests::Log                   &log,
                     const std::vector<study::CaseResult> &results)
  {
    const auto rows = rockcut_tests::read_csv("pressures/pressure.csv");
    const bool shape =
      rows.size() == 4 && rows[1].size() == 16 && rows[2].size() == 16 &&
      rows[3].size() == 16 && rows[0][10] == "mse_bound_MPa" &&
      rows[0][12] == "measured_over_bound" && results.size() == 3;
    log.check("pressure.csv: 3 cases of 16 columns", shape);
    if (!shape)
      return;
    // Sorted by pressure: 0 (case 1), 1000 (case 0), 3000 psi (case 2).
    const unsigned int order[3] = {1, 0, 2};
    const double       kp = passive(37), ucs = 114e6;
    const double       anchor = results[1].mse;
    log.check("pressure.csv: the 0 psi case converged with an MSE",
              results[1].status == "ok" && std::isfinite(anchor) && anchor > 0);
    for (unsigned int i = 0; i < 3; ++i)
      {
        const auto       &row = rows[i + 1];
        const auto       &r   = results[order[i]];
        const double      p   = r.configuration.confining_pressure;
        const std::string at =
          " at " + rockcut_tests::rounded(p / psi) + " psi";
        const double bound = anchor * (1 + (kp - 1) * p / ucs);
        log.check_relative("pressure.csv: pressure" + at,
                           std::stod(row[3]) + 1,
                           p + 1,
                           1e-9);
        log.check_relative("pressure.csv: UCS 114 MPa" + at,
                           std::stod(row[14]),
                           114,
                           1e-9);
        log.check_relative("pressure.csv: K_p" + at,
                           std::stod(row[15]),
                           kp,
                           1e-8);
        log.check_relative("pressure.csv: MSE = study's" + at,
                           std::stod(row[6]),
                           r.mse / 1e6,
                           1e-8);
        log.check_relative("pressure.csv: bound = E(0) (1 + (K_p - 1) p/UCS)" +
                             at,
                           std::stod(row[10]),
                           bound / 1e6,
                           1e-8);
        log.check_relative("pressure.csv: measured/bound" + at,
                           std::stod(row[12]),
                           r.mse / bound,
                           1e-8);
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log                       log;
  check_closed_forms(log);
  check_rows(log);
  check_case_list(log);
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    std::ofstream("pressures.prm") << study_prm();
  MPI_Barrier(MPI_COMM_WORLD);
  const RunParameters base = read_run_parameters("pressures.prm");
  check_case_parameters(log, base);
  const auto results = study::run_parametric_study(base, MPI_COMM_WORLD);
  MPI_Barrier(MPI_COMM_WORLD);
  bool converged = results.size() == 3;
  for (const auto &r : results)
    converged = converged && r.status == "ok";
  log.check("every case converged with its self-checks", converged);
  check_tables(log, {1000 * psi, 0, 3000 * psi});
  check_pressure_csv(log, results);
  if (std::system("command -v gnuplot > /dev/null 2>&1") == 0)
    log.check("figure_pressure.png made",
              std::filesystem::exists("pressures/figure_pressure.png"));
  return log.exit_code();
}
