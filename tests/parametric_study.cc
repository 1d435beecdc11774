// The parametric study on a tiny case: prm/smoke_2d.prm (a shallow
// indentation and drag, no damage, so the solution path is unique), three
// cases given as pairs (sharp / 10 deg, 0.010 in / 20 deg, 0.016 in /
// 30 deg). Run twice on 2 ranks: concurrently on two sub-communicators of
// one rank ('Ranks per case = 1') and one case after another on both ranks
// ('Ranks per case = 0'). study.csv must hold every case and every column
// with the case's geometry, every case must converge, and the two runs must
// give the same forces (1e-6): a case on one rank of a split communicator
// is the case on two ranks. (Cuts with damage and erosion may follow
// different paths on different rank counts, where failures of cells are
// nearly simultaneous; see doc/erosion.md.) A third run gives the 0.016 in
// case two mesh placements: placements.csv holds both, with mesh lines at
// the depth of cut and half a groove cell below it, and study.csv holds
// their mean and the standard error of the mean, computed here again from
// placements.csv.
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/study/parametric_study.h>

#include <fstream>
#include <sstream>

#include "rockcut_tests.h"

using namespace rockcut;

namespace
{
  std::string
  study_prm(const unsigned int ranks_per_case,
            const std::string &directory,
            const unsigned int placements = 1)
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
      << " set Ranks per case   = " << ranks_per_case << "\nend\n"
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
      runs.size() == 3 && runs[1].size() == 12 && runs[2].size() == 12;
    log.check("placements.csv has 2 placements of 12 columns", shape);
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
                                                  "normal_force_error_N"});
  log.check("study.csv has 3 cases of 15 columns",
            rows.size() == 4 && rows[1].size() == 15 && rows[2].size() == 15 &&
              rows[3].size() == 15);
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
  return log.exit_code();
}
