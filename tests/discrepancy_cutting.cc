// The cutting side of the discrepancy workflow, on the coarse demo cut
// (prm/discrepancy_demo_cut.prm, 452 dofs) shortened to 2 mm:
//  - tests.csv with cutting rows (back-rake, chamfer, depth of cut; empty
//    cells of triaxial rows) reads and writes back the same;
//  - observations of cutting channels are refused for a triaxial test;
//  - the rock model's prediction of a cutting test with the interface
//    friction effect at 0.3 equals the mean of two cuts run directly by the
//    simulator with 'Contact/Friction coefficient = 0.3' and the staggered
//    start positions (an independent computation of the same cuts);
//  - the interface-friction and build-up effects change the cutting
//    forces and leave the triaxial predictions exactly unchanged (and are
//    served from the cache there); both change the forces by more than
//    5 %, and the build-up raises Fn/Fc (a more negative rake face);
//  - 'Simulation type = synthetic data' writes both force channels of a
//    cutting test, block steady, with sigma = 10 N + 5 %.
#include <rockcut/config.h>
#include <rockcut/discrepancy/discrepancy_run.h>
#include <rockcut/discrepancy/observations.h>
#include <rockcut/discrepancy/rock_model.h>
#include <rockcut/parameters/input_error.h>
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/solver/simulator.h>

#include <filesystem>
#include <fstream>

#include "rockcut_tests.h"

using namespace rockcut;

namespace
{
  /** The demo material and cut, shortened to 2 mm in 60 steps. */
  std::string
  setup()
  {
    return "include " + std::string(ROCKCUT_SOURCE_DIR) +
           "/prm/discrepancy_demo_material.prm\ninclude " +
           std::string(ROCKCUT_SOURCE_DIR) +
           "/prm/discrepancy_demo_cut.prm\n"
           "subsection Cutter\n  set Cut length = 2 mm\nend\n"
           "subsection Loading\n  set Cut steps = 60\nend\n";
  }

  void
  write_files()
  {
    std::ofstream("tests.csv")
      << "test_id,kind,confinement_Pa,strain_rate_per_s,back_rake_deg,"
         "chamfer_m,depth_of_cut_m\n"
         "T21,triaxial,20684271.9,1e-05,,,\n"
         "C30,cutting,20684271.9,1e-05,30,0.0004064,0.00127\n";
    std::ofstream("observations.csv")
      << "test_id,channel,x,y,unit,sigma,block\n"
         "T21,deviatoric_stress,0.004,150,MPa,2,peak\n"
         "C30,cutting_force,0,0.6,kN,0.05,steady\n"
         "C30,normal_force,0,400,N,30,steady\n";
    std::ofstream("bad_observations.csv")
      << "test_id,channel,x,y,unit,sigma,block\n"
         "T21,cutting_force,0,600,N,30,steady\n";
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log                       log;
  write_files();
  const auto tests = discrepancy::read_tests("tests.csv", "Tests file");
  log.check("tests.csv: the cutting row's configuration",
            tests.size() == 2 &&
              tests[1].kind == discrepancy::TestKind::cutting &&
              std::abs(tests[1].back_rake - M_PI / 6) < 1e-12 &&
              std::abs(tests[1].chamfer - 0.0004064) < 1e-15 &&
              std::abs(tests[1].depth_of_cut - 0.00127) < 1e-15);
  log.check("tests.csv: empty cells of a triaxial row are unset",
            std::isnan(tests[0].back_rake) && std::isnan(tests[0].chamfer));
  discrepancy::write_tests("tests_again.csv", tests);
  const auto again = discrepancy::read_tests("tests_again.csv", "Tests file");
  log.check("tests.csv: written and read back the same",
            again.size() == 2 && again[1].back_rake == tests[1].back_rake &&
              again[1].chamfer == tests[1].chamfer &&
              std::isnan(again[0].depth_of_cut));
  const auto observations =
    discrepancy::read_observations("observations.csv", tests, "Observations");
  log.check("observations: kN converted to N",
            std::abs(observations[1].value - 600) < 1e-9 &&
              std::abs(observations[1].sigma - 50) < 1e-9);
  try
    {
      discrepancy::read_observations("bad_observations.csv",
                                     tests,
                                     "Observations");
      log.check("a cutting channel of a triaxial test is refused", false);
    }
  catch (const InputError &e)
    {
      log.check("a cutting channel of a triaxial test is refused",
                std::string(e.what()).find("of a triaxial test") !=
                  std::string::npos);
    }

  // The rock model: initial strength, then the two interface effects.
  const RunParameters parameters = read_run_parameters_from_string(
    "set Simulation type = cutting\n" + setup());
  discrepancy::RockModelOptions options;
  options.cutting_setup = std::make_shared<const RunParameters>(parameters);
  options.cutting.realisations = 2;
  options.cache_directory      = "cache";
  std::filesystem::remove_all("cache");
  std::filesystem::create_directories("cache");
  const discrepancy::RockModel model(parameters.material,
                                     {"initial strength"},
                                     {"interface friction", "build-up"},
                                     tests,
                                     observations,
                                     options,
                                     MPI_COMM_WORLD);
  const double                 sigma0 = model.parameters()[0].start;
  const auto                   predictions =
    model.predict({{sigma0, 0, 0}, {sigma0, 0.3, 0}, {sigma0, 0, 0.2e-3}});
  const auto &base = predictions[0], &friction = predictions[1],
             &build_up = predictions[2];

  // The same cuts run directly by the simulator.
  double fc = 0, fn = 0;
  for (unsigned int k = 0; k < 2; ++k)
    {
      RunParameters p                = parameters;
      p.simulation_type              = SimulationType::cutting;
      p.contact.friction_coefficient = 0.3;
      p.cutter.back_rake_angle       = tests[1].back_rake;
      p.cutter.chamfer_size          = tests[1].chamfer;
      p.cutter.depth_of_cut          = tests[1].depth_of_cut;
      p.boundary.confining_pressure  = tests[1].confinement;
      p.output.steady_window_start   = 0.3;
      p.output.screen                = false;
      p.cutter.initial_position -= 0.3e-3 * k / 2;
      const solver::RunResult r =
        solver::run_simulation(p, MPI_COMM_SELF, false);
      fc += r.window.cutting_force / 2;
      fn += r.window.normal_force / 2;
    }
  log.check_below("friction 0.3: Fc of the model equals the direct cuts",
                  std::abs(friction[1] - fc) / fc,
                  1e-12);
  log.check_below("friction 0.3: Fn of the model equals the direct cuts",
                  std::abs(friction[2] - fn) / fn,
                  1e-12);
  log.check("interface effects leave the triaxial test unchanged",
            friction[0] == base[0] && build_up[0] == base[0]);
  log.check("the triaxial runs of the interface effects come from the cache",
            model.n_cache_hits() == 2);
  // Friction changes how cells fail ahead of the cutter, so its sign in an
  // eroding cut is not fixed: here (30 deg, 2 mm) it lowers both forces.
  log.check("friction 0.3 changes Fc and Fn by more than 5 %",
            std::abs(friction[1] - base[1]) > 0.05 * base[1] &&
              std::abs(friction[2] - base[2]) > 0.05 * base[2]);
  log.check("a 0.2 mm build-up raises the force angle Fn/Fc by more than 10 %",
            build_up[2] / build_up[1] > 1.1 * base[2] / base[1]);
  std::cout << "window forces, base: Fc " << std::lround(base[1] / 10) * 10
            << " N, Fn " << std::lround(base[2] / 10) * 10 << " N (rounded)\n";

  // Synthetic cutting data.
  discrepancy::run_synthetic_data_mode(
    read_run_parameters_from_string(
      "set Simulation type = synthetic data\n" + setup() +
      "subsection Synthetic data\n  set Tests file = tests.csv\n"
      "  set Hidden effects = interface friction : 0.3\n"
      "  set Cutting realisations = 2\n  set Relative force noise = 0.05\n"
      "end\nsubsection Output\n  set Output directory = synthetic\n"
      "  set Existing directory = overwrite\n  set Screen output = test\n"
      "end\n"),
    MPI_COMM_WORLD);
  const auto written =
    discrepancy::read_observations("synthetic/observations.csv",
                                   tests,
                                   "Observations");
  unsigned int n_force  = 0;
  bool         sigma_ok = true;
  for (const auto &o : written)
    if (discrepancy::is_cutting_channel(o.channel))
      {
        ++n_force;
        sigma_ok = sigma_ok && o.block == "steady" && o.sigma > 10 &&
                   std::abs(o.sigma - 10 - 0.05 * std::abs(o.value)) <
                     0.05 * 5 * o.sigma;
      }
  log.check("synthetic data: two force channels of the cutting test",
            n_force == 2);
  log.check("synthetic data: block steady, sigma about 10 N + 5 %", sigma_ok);
  return log.exit_code();
}
