// The parametric study on a tiny case: prm/smoke_2d.prm (a shallow
// indentation and drag) with the damage and softening of its material off,
// so that the solution path is unique, three
// cases given as pairs (sharp / 10 deg, 0.010 in / 20 deg, 0.016 in /
// 30 deg). Run twice on 2 ranks: concurrently on two sub-communicators of
// one rank ('Ranks per case = 1') and one case after another on both ranks
// ('Ranks per case = 0'). study.csv must hold every case and every column
// with the case's geometry and the base run's confining pressure (no
// 'Confining pressures'), every case must converge, and the two runs must
// give the same forces (1e-6): a case on one rank of a split communicator
// is the case on two ranks. (Cuts with damage and erosion may follow
// different paths on different rank counts, where failures of cells are
// nearly simultaneous; see doc/erosion.md.) A third run gives the 0.016 in
// case two mesh placements: placements.csv holds both, with mesh lines at
// the depth of cut and half a groove cell below it, and study.csv holds
// their mean and the standard error of the mean, computed here again from
// placements.csv. A fourth run gives that case groove levels 1 and 2 with
// two placements each: the level-1 case gets half the cut steps (and each
// placement's forces.csv ends every planned step), the finer
// one has more dofs, and objectivity.csv holds the change of Fc from one
// level to the next with its standard error, computed here again from
// study.csv. relative_change() and objectivity_verdict() are checked on
// numbers worked out by hand.
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/study/objectivity.h>
#include <rockcut/study/parametric_study.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "rockcut_tests.h"

using namespace rockcut;

namespace
{
  std::string
  study_prm(const unsigned int ranks_per_case,
            const std::string &directory,
            const unsigned int placements = 1,
            const std::string &levels     = "")
  {
    std::ostringstream s;
    s << "include " SOURCE_DIR "/../prm/smoke_2d.prm\n"
      << "set Simulation type = parametric study\n"
      << "subsection Parametric study\n"
      << (placements == 1 ?
            " set Chamfer sizes    = sharp, 0.010 in, 0.016 in\n"
            " set Back rake angles = 10 deg, 20 deg, 30 deg\n"
            " set Case list        = pairs\n" :
            " set Chamfer sizes    = 0.016 in\n"
            " set Back rake angles = 30 deg\n")
      << " set Mesh placements  = " << placements << "\n"
      << " set Groove refinement levels = " << levels << "\n"
      << " set Ranks per case   = " << ranks_per_case
      << "\nend\n"
      // No damage and no softening: the solution path stays unique, and the
      // shrunk cut converges with the current rock law (with them on, the
      // smoke cut stops or fails its admissibility check; the test asserts
      // the study, not the rock law). The load steps of the implicit engine
      // are what the groove levels' cut steps scale; the Drucker-Prager
      // cone's consistent tangent converges Newton to round-off, so that
      // the concurrent and sequential runs agree to 1e-6.
      << "subsection Solver\n set Time integration = quasi-static\nend\n"
      << rockcut_tests::smooth_rock()
      << "subsection Output\n set Output directory = " << directory
      << "\n set Existing directory = overwrite\n"
      << " set Visualization format = none\n set Screen output = test\nend\n";
    return s.str();
  }

  /**
   * The two-placement study: its mesh lines, and its mean and standard
   * error against those computed from placements.csv.
   */
  void
  check_placements(rockcut_tests::Log                   &log,
                   const std::vector<study::CaseResult> &results)
  {
    const auto runs = rockcut_tests::read_csv("placements/placements.csv");
    const bool shape =
      runs.size() == 3 && runs[1].size() == 17 && runs[2].size() == 17;
    log.check("placements.csv has 2 placements of 17 columns", shape);
    if (!shape || results.size() != 1)
      return;
    const double doc = 0.01 * 0.0254, groove_cell = 1.2e-3 / 4;
    log.check_below("placement 0: mesh line at the depth of cut",
                    std::abs(std::stod(runs[1][3]) - doc),
                    1e-12);
    log.check_below("placement 1: mesh line half a groove cell deeper",
                    std::abs(std::stod(runs[2][3]) - doc - groove_cell / 2),
                    1e-12);
    const double a = std::stod(runs[1][6]), b = std::stod(runs[2][6]);
    log.check("both placements converged and press on the rock",
              runs[1][11] == "ok" && runs[2][11] == "ok" && a > 0 && b > 0);
    log.check_relative("case Fc = mean of the placements' Fc",
                       results[0].cutting_force,
                       (a + b) / 2,
                       1e-6);
    log.check_relative("case Fc error = |Fc_0 - Fc_1|/2 (two placements)",
                       results[0].cutting_force_error,
                       std::abs(a - b) / 2,
                       1e-6);
    log.check("case reports 2 placements", results[0].n_placements == 2);
  }

  /**
   * Whether a run's forces.csv has a converged row at the end of each of
   * @p n planned cut steps, time 1 + k/n (cutbacks add rows between them).
   */
  bool
  planned_steps_done(const std::string &directory, const unsigned int n)
  {
    const auto rows = rockcut_tests::read_csv(directory + "/forces.csv");
    for (unsigned int k = 1; k <= n; ++k)
      {
        bool found = false;
        for (const auto &row : rows)
          found =
            found || (row.size() > 1 && row[0] != "step" &&
                      std::abs(std::stod(row[1]) - 1 - double(k) / n) < 1e-9);
        if (!found)
          return false;
      }
    return true;
  }

  /** The two-level study: cut steps, dofs and objectivity.csv. */
  void
  check_levels(rockcut_tests::Log                   &log,
               const RunParameters                  &base,
               const std::vector<study::CaseResult> &results)
  {
    const auto rows  = rockcut_tests::read_csv("levels/study.csv");
    const bool shape = results.size() == 2 && rows.size() == 3 &&
                       rows[1].size() == 20 && rows[2].size() == 20;
    log.check("levels: study.csv has 2 cases of 20 columns", shape);
    if (!shape)
      return;
    log.check("levels: the cases are at groove levels 1 and 2",
              rows[1][15] == "1" && rows[2][15] == "2");
    const auto steps = [&](const unsigned int i) {
      return study::case_parameters(base, results[i].configuration, 0, 2, "")
        .loading.cut_steps;
    };
    log.check("levels: level 1 gets half the cut steps of level 2 (1, 2)",
              steps(0) == 1 && steps(1) == 2);
    log.check("levels: every planned cut step converged in each placement",
              planned_steps_done("levels/case_00_p0", 1) &&
                planned_steps_done("levels/case_00_p1", 1) &&
                planned_steps_done("levels/case_01_p0", 2) &&
                planned_steps_done("levels/case_01_p1", 2));
    log.check("levels: level 2 has more dofs than level 1",
              std::stod(rows[2][16]) > std::stod(rows[1][16]));
    const auto table = rockcut_tests::read_csv("levels/objectivity.csv");
    const bool one   = table.size() == 2 && table[1].size() == 18;
    log.check("levels: objectivity.csv holds one level pair", one);
    if (!one)
      return;
    const double a = std::stod(rows[1][5]), ea = std::stod(rows[1][13]);
    const double b = std::stod(rows[2][5]), eb = std::stod(rows[2][13]);
    log.check_relative("levels: Fc change = 100 (Fc_2/Fc_1 - 1) %",
                       1 + std::stod(table[1][12]) / 100,
                       b / a,
                       1e-6);
    const double error =
      100 * (b / a) * std::sqrt(ea * ea / (a * a) + eb * eb / (b * b));
    log.check_relative("levels: Fc change error from the case errors",
                       std::stod(table[1][13]) + 1e-300,
                       error + 1e-300,
                       1e-6);
  }

  /** relative_change() and objectivity_verdict() on worked numbers. */
  void
  check_formulas(rockcut_tests::Log &log)
  {
    // 100 +- 3 to 110 +- 4: 0.1 +- 1.1 sqrt(0.03^2 + (4/110)^2).
    const auto change = study::relative_change(100, 3, 110, 4);
    log.check_relative("relative change 100 -> 110", change.first, 0.1, 1e-12);
    log.check_relative("its error 0.05185557", change.second, 0.05185557, 1e-6);
    log.check("5 +- 1 % is objective within 10 %",
              study::objectivity_verdict(0.05, 0.01, 0.1) == "objective");
    log.check("-30 +- 5 % is not objective",
              study::objectivity_verdict(-0.3, 0.05, 0.1) == "not objective");
    log.check("8 +- 2 % is undecided",
              study::objectivity_verdict(0.08, 0.02, 0.1) == "undecided");
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log                       log;
  // One rank writes the files, the others wait: with every rank writing,
  // a rank could read a file another had just truncated (and then run with
  // the default output directory).
  if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
    {
      std::ofstream("concurrent.prm") << study_prm(1, "concurrent");
      std::ofstream("sequential.prm") << study_prm(0, "sequential");
      std::ofstream("placements.prm") << study_prm(1, "placements", 2);
      std::ofstream("levels.prm") << study_prm(1, "levels", 2, "1, 2");
    }
  MPI_Barrier(MPI_COMM_WORLD);
  const auto concurrent =
    study::run_parametric_study(read_run_parameters("concurrent.prm"),
                                MPI_COMM_WORLD);
  const auto sequential =
    study::run_parametric_study(read_run_parameters("sequential.prm"),
                                MPI_COMM_WORLD);

  const auto rows = rockcut_tests::read_csv("concurrent/study.csv");
  log.check("study.csv header",
            !rows.empty() &&
              rows[0] == std::vector<std::string>{"case",
                                                  "chamfer_size_m",
                                                  "back_rake_deg",
                                                  "mse_MPa",
                                                  "mse_nominal_MPa",
                                                  "cutting_force_N",
                                                  "normal_force_N",
                                                  "aggressiveness",
                                                  "force_angle_deg",
                                                  "wall_time_s",
                                                  "status",
                                                  "placements",
                                                  "mse_error_MPa",
                                                  "cutting_force_error_N",
                                                  "normal_force_error_N",
                                                  "groove_levels",
                                                  "dofs",
                                                  "confining_pressure_Pa",
                                                  "mass_scaling_factor",
                                                  "damping_share"});
  log.check("study.csv has 3 cases of 20 columns",
            rows.size() == 4 && rows[1].size() == 20 && rows[2].size() == 20 &&
              rows[3].size() == 20);
  const double chamfers[]   = {0, 0.010 * 0.0254, 0.016 * 0.0254};
  const double back_rakes[] = {10, 20, 30};
  for (unsigned int i = 0; i < 3 && rows.size() == 4; ++i)
    {
      const std::string c = "case " + std::to_string(i);
      log.check_below(c + " chamfer in study.csv",
                      std::abs(std::stod(rows[i + 1][1]) - chamfers[i]),
                      1e-12);
      log.check_below(c + " back-rake in study.csv",
                      std::abs(std::stod(rows[i + 1][2]) - back_rakes[i]),
                      1e-9);
      // No 'Confining pressures': smoke_2d.prm's 3000 psi.
      log.check_relative(c + " base run's pressure in study.csv",
                         std::stod(rows[i + 1][17]),
                         3000 * 6894.757293168361,
                         1e-8);
      log.check(c + " converged with its self-checks",
                rows[i + 1][10] == "ok" && concurrent[i].status == "ok" &&
                  sequential[i].status == "ok");
      log.check(c + " the cutter presses on the rock: Fn > 0",
                concurrent[i].normal_force > 0);
      log.check_relative(c + " Fc concurrent = sequential",
                         concurrent[i].cutting_force,
                         sequential[i].cutting_force,
                         1e-6);
      log.check_relative(c + " Fn concurrent = sequential",
                         concurrent[i].normal_force,
                         sequential[i].normal_force,
                         1e-6);
      log.check(c + " window samples written",
                std::ifstream("concurrent/case_0" + std::to_string(i) +
                              "/window_samples.csv")
                  .good());
    }
  const auto placements =
    study::run_parametric_study(read_run_parameters("placements.prm"),
                                MPI_COMM_WORLD);
  // Rank 0 writes placements.csv after the study's last collective call.
  MPI_Barrier(MPI_COMM_WORLD);
  check_placements(log, placements);
  const RunParameters levels_base = read_run_parameters("levels.prm");
  const auto levels = study::run_parametric_study(levels_base, MPI_COMM_WORLD);
  MPI_Barrier(MPI_COMM_WORLD);
  check_levels(log, levels_base, levels);
  check_formulas(log);
  return log.exit_code();
}
