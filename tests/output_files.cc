// What a run writes: forces.csv with the documented columns (one row per
// step), summary.json with the metrics (aggressiveness and force angle
// consistent with the forces), original.prm with the includes expanded, the
// visualization in PVTU and in HDF5/XDMF with every documented field, and
// an earlier run's results kept as <dir>.previous-1.
#include <rockcut/config.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "rockcut_tests.h"

namespace
{
  namespace fs = std::filesystem;

  std::string
  read(const fs::path &filename)
  {
    return rockcut_tests::read_file(filename.string());
  }

  bool
  run(const std::string &format)
  {
    std::ofstream("run.prm")
      << "include " SOURCE_DIR "/../prm/smoke_2d.prm\n"
      << "subsection Loading\n set Indentation steps = 2\n"
      << " set Cut steps = 1\nend\n"
      // The load steps' files, on a law without softening or damage that
      // Newton carries in two indentation steps.
      << "subsection Solver\n set Time integration = quasi-static\nend\n"
      << rockcut_tests::smooth_rock()
      << "subsection Output\n set Output directory = results\n"
      << " set Visualization format = " << format << "\nend\n";
    const std::string command =
      std::string(ROCKCUT_BINARY_DIR) + "/rockcut run.prm > run.log 2>&1";
    return std::system(command.c_str()) == 0;
  }

  /** The numbers of summary.json by key. */
  std::map<std::string, double>
  summary_numbers(const fs::path &filename)
  {
    std::map<std::string, double> numbers;
    std::istringstream            in(read(filename));
    std::string                   line;
    while (std::getline(in, line))
      {
        const auto open  = line.find('"');
        const auto colon = line.find("\": ");
        if (open == std::string::npos || colon == std::string::npos)
          continue;
        const std::string key = line.substr(open + 1, colon - open - 1);
        try
          {
            numbers[key] = std::stod(line.substr(colon + 3));
          }
        catch (...)
          {}
      }
    return numbers;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log                       log;
  fs::remove_all("results");
  fs::remove_all("results.previous-1");

  log.check("first run (vtu) succeeds", run("vtu"));
  const std::string forces = read("results/forces.csv");
  const std::string header = forces.substr(0, forces.find('\n'));
  for (const char *column : {"step",
                             "time",
                             "cutter_x_m",
                             "Fc_N",
                             "Fn_N",
                             "Fl_N",
                             "newton_iterations",
                             "linear_iterations",
                             "active_set_size",
                             "eroded_volume_m3",
                             "distortion_cells"})
    log.check(std::string("forces.csv has column ") + column,
              header.find(column) != std::string::npos);
  log.check("forces.csv: header and one row per step (3 steps)",
            std::count(forces.begin(), forces.end(), '\n') == 4);

  const auto numbers = summary_numbers("results/summary.json");
  for (const char *key : {"n_dofs",
                          "n_mpi_ranks",
                          "wall_time_s",
                          "cutting_force_N",
                          "normal_force_N",
                          "aggressiveness",
                          "force_angle_deg",
                          "unequilibrated_removals"})
    log.check(std::string("summary.json has ") + key, numbers.count(key) == 1);
  if (numbers.count("cutting_force_N") && numbers.count("normal_force_N") &&
      numbers.count("aggressiveness") && numbers.count("force_angle_deg"))
    {
      const double Fc = numbers.at("cutting_force_N"),
                   Fn = numbers.at("normal_force_N");
      // One step in the steady window: the mean ratio is the ratio.
      log.check_relative("aggressiveness = Fc/Fn",
                         numbers.at("aggressiveness"),
                         Fc / Fn,
                         1e-9);
      log.check_relative("force angle = atan(Fn/Fc)",
                         numbers.at("force_angle_deg"),
                         std::atan2(Fn, Fc) * 180 / M_PI,
                         1e-9);
    }
  log.check("one MPI rank recorded",
            numbers.count("n_mpi_ranks") && numbers.at("n_mpi_ranks") == 1);
  log.check("original.prm holds the expanded input",
            read("results/original.prm").find("Carthage limestone") !=
              std::string::npos);
  const std::string pvtu = read("results/solution_00003.pvtu");
  for (const char *field : {"displacement",
                            "stress_xx",
                            "von_mises_q",
                            "equivalent_plastic_strain",
                            "contact_pressure",
                            "active_set",
                            "eroded",
                            "vented",
                            "mpi_rank"})
    log.check(std::string("PVTU has field ") + field,
              pvtu.find(field) != std::string::npos);
  log.check("solution.pvd written", fs::exists("results/solution.pvd"));

  log.check("second run (hdf5) succeeds", run("hdf5"));
  log.check("earlier results kept in results.previous-1",
            read("results.previous-1/forces.csv") == forces);
  const std::string xdmf = read("results/solution.xdmf");
  for (const char *field :
       {"displacement", "stress_yy", "contact_pressure", "mpi_rank"})
    log.check(std::string("XDMF has field ") + field,
              xdmf.find(field) != std::string::npos);
  log.check("HDF5 file written", fs::exists("results/solution_00003.h5"));
  return log.exit_code();
}
