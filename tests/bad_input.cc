// Every class of bad input (an unknown entry, a value out of bounds, an
// unknown unit, inconsistent geometry or material, a missing file, a bad
// command line) makes rockcut exit non-zero with exactly one line on stderr
// that names the entry and what is allowed, and leaves an existing output
// directory untouched.
#include <rockcut/config.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "rockcut_tests.h"

namespace
{
  namespace fs = std::filesystem;

  /** Run rockcut on @p arguments; return the exit code. */
  int
  run_rockcut(const std::string &arguments)
  {
    const std::string command = std::string(ROCKCUT_BINARY_DIR) + "/rockcut " +
                                arguments + " > stdout.txt 2> stderr.txt";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  void
  check_case(rockcut_tests::Log             &log,
             const std::string              &name,
             const std::string              &prm_body,
             const std::vector<std::string> &expected,
             const std::string              &arguments = "bad.prm")
  {
    // An output directory with earlier results.
    fs::remove_all("existing-output");
    fs::remove_all("existing-output.previous-1");
    fs::create_directories("existing-output");
    std::ofstream("existing-output/forces.csv") << "earlier results\n";
    std::ofstream("bad.prm") << "include " SOURCE_DIR "/../prm/smoke_2d.prm\n"
                             << "subsection Output\n"
                             << "  set Output directory = existing-output\n"
                             << "end\n"
                             << prm_body << "\n";

    const int         code  = run_rockcut(arguments);
    const std::string error = rockcut_tests::read_file("stderr.txt");
    const bool single = !error.empty() && error.find('\n') == error.size() - 1;
    log.check(name + ": non-zero exit", code != 0);
    log.check(name + ": one line on stderr", single, "(" + error + ")");
    for (const std::string &text : expected)
      log.check(name + ": message names '" + text + "'",
                error.find(text) != std::string::npos,
                "(" + error + ")");
    log.check(name + ": earlier results untouched",
              rockcut_tests::read_file("existing-output/forces.csv") ==
                  "earlier results\n" &&
                std::distance(fs::directory_iterator("existing-output"),
                              fs::directory_iterator()) == 1 &&
                !fs::exists("existing-output.previous-1"));
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log                       log;
  check_case(log,
             "unknown entry",
             "subsection Cutter\n set Diameterr = 16 mm\nend",
             {"Diameterr", "bad.prm:6"});
  check_case(log, "unknown subsection", "subsection Cuttr\nend", {"Cuttr"});
  check_case(log,
             "value out of bounds",
             "subsection Cutter\n set Back rake angle = 75 deg\nend",
             {"Back rake angle", "75 deg", "allowed", "[0 deg, 60 deg)"});
  check_case(log,
             "value out of bounds (integer)",
             "subsection Loading\n set Cut steps = -3\nend",
             {"Cut steps", "allowed"});
  check_case(log,
             "unknown unit",
             "subsection Cutter\n set Depth of cut = 0.05 furlong\nend",
             {"Depth of cut", "units: ", "in"});
  check_case(
    log,
    "not a number",
    "subsection Boundary conditions\n set Confining pressure = high\nend",
    {"Confining pressure", "psi"});
  check_case(log,
             "depth of cut above the sample height",
             "subsection Rock sample\n set Height = 1 mm\nend\nsubsection "
             "Cutter\n set Depth of cut = 0.05 in\nend",
             {"Cutter/Depth of cut", "Rock sample/Height"});
  check_case(log,
             "chamfer not smaller than the thickness",
             "subsection Cutter\n set Chamfer size = 3.5 mm\nend",
             {"Cutter/Chamfer size", "Thickness"});
  check_case(log,
             "dilation above friction",
             "subsection Material\n subsection Yield\n  set Dilation angle = "
             "40 deg\n end\nend",
             {"Dilation angle", "Friction angle"});
  check_case(log,
             "hardening table not increasing",
             "subsection Material\n subsection Hardening\n  set Table = 0 : 60 "
             "MPa, 0.002 : 80 MPa, 0.001 : 90 MPa\n end\nend",
             {"Material/Hardening/Table", "increase"});
  check_case(log,
             "maximum damage 0",
             "subsection Material\n subsection Damage\n  set Maximum damage = "
             "0\n end\nend",
             {"Maximum damage", "(0, 1]"});
  check_case(log,
             "maximum damage above 1",
             "subsection Material\n subsection Damage\n  set Maximum damage = "
             "1.5\n end\nend",
             {"Maximum damage", "allowed"});
  check_case(log,
             "negative tensile fracture energy",
             "subsection Material\n subsection Damage\n  subsection Tension "
             "cut-off\n   set Tensile fracture energy = -5\n  end\n end\nend",
             {"Tensile fracture energy", "allowed"});
  check_case(log,
             "negative tensile regularisation length",
             "subsection Material\n subsection Damage\n  subsection Tension "
             "cut-off\n   set Regularisation length = -0.1 mm\n  end\n "
             "end\nend",
             {"Regularisation length", "positive length"});
  check_case(log,
             "residual friction above the peak",
             "subsection Material\n subsection Softening\n  set Residual "
             "friction angle = 50 deg\n end\nend",
             {"Material/Softening/Residual friction angle", "peak"});
  check_case(log,
             "softening on a Drucker-Prager cone",
             "subsection Material\n subsection Yield\n  set Surface = drucker "
             "prager\n end\nend",
             {"Material/Softening/Enable softening", "mohr coulomb"});
  check_case(log,
             "softening strain 0",
             "subsection Material\n subsection Softening\n  set Softening "
             "strain = 0\n end\nend",
             {"Material/Softening/Softening strain", "positive"});
  check_case(log,
             "tensile regularisation length not a length",
             "subsection Material\n subsection Damage\n  subsection Tension "
             "cut-off\n   set Regularisation length = crack\n  end\n "
             "end\nend",
             {"Tension cut-off/Regularisation length", "positive length"});
  check_case(log,
             "mesh line below the sample",
             "subsection Rock sample\n set Mesh line depth = 5 mm\nend",
             {"Rock sample/Mesh line depth", "height"});
  check_case(log,
             "floor strip reaching the surface",
             "subsection Mesh refinement\n set Floor refinement levels = 1\n "
             "set Floor band half-thickness = 5 mm\nend",
             {"Mesh refinement/Floor band half-thickness", "depth of cut"});
  check_case(log,
             "study groove levels not increasing",
             "subsection Parametric study\n set Groove refinement levels = 3, "
             "2\nend",
             {"Parametric study/Groove refinement levels", "increase"});
  check_case(log,
             "study mass-scaling multiples not decreasing",
             "subsection Parametric study\n set Mass scaling factors = 17.5, "
             "35\nend",
             {"Parametric study/Mass scaling factors", "decrease"});
  check_case(log,
             "study over groove levels and multiples at once",
             "subsection Parametric study\n set Mass scaling factors = 35, "
             "17.5\n set Groove refinement levels = 2, 3\nend",
             {"Parametric study/Mass scaling factors", "not both"});
  check_case(log,
             "negative study pressure",
             "subsection Parametric study\n set Confining pressures = 0 psi, "
             "-1000 psi\nend",
             {"Confining pressures", "bad.prm:6", "allowed", "[0 MPa"});
  check_case(log,
             "study pressure without a pressure unit",
             "subsection Parametric study\n set Confining pressures = 3000 "
             "m\nend",
             {"Confining pressures", "allowed", "psi"});
  check_case(log,
             "study pressure listed twice",
             "subsection Parametric study\n set Confining pressures = 1000 "
             "psi, 0 psi, 1000 psi\nend",
             {"Parametric study/Confining pressures", "once"});
  check_case(log,
             "pre-cut groove with the quasi-static engine",
             "subsection Cutter\n set Pre-cut groove = true\nend\n"
             "subsection Solver\n set Time integration = quasi-static\nend",
             {"Cutter/Pre-cut groove", "explicit"});
  check_case(log,
             "negative friction coefficient",
             "subsection Contact\n set Friction coefficient = -0.1\nend",
             {"Friction coefficient", "allowed"});
  check_case(log,
             "chip hold-down not a boolean",
             "subsection Erosion\n set Chip hold-down = maybe\nend",
             {"Chip hold-down", "maybe", "allowed"});
  check_case(
    log,
    "friction on total normal stress not a boolean",
    "subsection Contact\n set Friction on total normal stress = yes please\nend",
    {"Friction on total normal stress", "allowed"});
  check_case(log,
             "erosion without damage",
             "subsection Material\n subsection Damage\n  set Enable damage = "
             "false\n  subsection Tension cut-off\n   set Tensile strength = "
             "0 MPa\n  end\n end\nend\nsubsection Erosion\n set Enable "
             "erosion = true\n set Distortion limit = 0\nend",
             {"Erosion/Enable erosion", "Enable damage"});
  check_case(log,
             "steady window neither auto nor a fraction",
             "subsection Output\n set Steady window start = half\nend",
             {"Steady window start", "auto"});
  check_case(log,
             "both mass scaling targets",
             "subsection Solver\n subsection Explicit\n  set Target time step "
             "= 0.1 us\n  set Target time step factor = 35\n end\nend",
             {"Target time step factor", "not both"});
  check_case(log,
             "cut leaves the sample",
             "subsection Cutter\n set Cut length = 20 mm\nend",
             {"Cutter/Cut length", "outside the sample"});
  check_case(log,
             "2D cut direction off the x axis",
             "subsection Cutter\n set Cut direction = 90 deg\nend",
             {"Cutter/Cut direction"});
  check_case(log,
             "missing mesh file",
             "subsection Rock sample\n set Mesh source = gmsh\n set Mesh file "
             "= nowhere.msh\nend",
             {"Rock sample/Mesh file", "nowhere.msh"});
  check_case(log,
             "missing calibration data",
             "set Simulation type = calibration\nsubsection Calibration\n set "
             "Data file = nowhere.csv\nend",
             {"Calibration/Data file", "nowhere.csv"});
  std::ofstream("no_stress.csv") << "confinement_Pa,axial_strain\n0,0\n";
  check_case(log,
             "calibration data without a stress column",
             "set Simulation type = calibration\nsubsection Calibration\n set "
             "Data file = no_stress.csv\nend",
             {"Calibration/Data file", "deviatoric_stress_Pa"});
  check_case(log,
             "fitting softening of a material without softening",
             "set Simulation type = calibration\nsubsection Material\n "
             "subsection Softening\n  set Enable softening = false\n "
             "end\nend\nsubsection Calibration\n set Data file = " SOURCE_DIR
             "/../data/carthage_triaxial.csv\n set Fitted parameters = "
             "softening strain\nend",
             {"Calibration/Fitted parameters", "Enable softening"});
  std::ofstream("disc_tests.csv")
    << "test_id,kind,confinement_Pa,strain_rate_per_s\nA,triaxial,0,1e-5\n";
  std::ofstream("disc_zero_sigma.csv")
    << "test_id,channel,x,y,unit,sigma,block\n"
       "A,deviatoric_stress,0.001,50,MPa,0,pre-peak\n";
  check_case(log,
             "observation with zero sigma",
             "set Simulation type = discrepancy\nsubsection Discrepancy\n set "
             "Tests file = disc_tests.csv\n set Observations file = "
             "disc_zero_sigma.csv\nend",
             {"Discrepancy/Observations file", "line 2", "sigma"});
  std::ofstream("disc_cutting.csv")
    << "test_id,kind,confinement_Pa,strain_rate_per_s,back_rake_deg\n"
       "C,cutting,0,1e-5,95\n";
  check_case(log,
             "cutting test with a back-rake of 95 deg",
             "set Simulation type = discrepancy\nsubsection Discrepancy\n set "
             "Tests file = disc_cutting.csv\n set Observations file = "
             "disc_zero_sigma.csv\nend",
             {"Discrepancy/Tests file", "line 2", "back_rake_deg must be in"});
  check_case(log,
             "unknown hidden effect",
             "set Simulation type = synthetic data\nsubsection Synthetic "
             "data\n set Tests file = disc_tests.csv\n set Hidden effects = "
             "glue : 1\nend",
             {"Synthetic data/Hidden effects", "glue", "allowed"});
  check_case(log,
             "negative confinement",
             "set Simulation type = triaxial\nsubsection Triaxial test\n set "
             "Confinements = 0 MPa, -5 MPa\nend",
             {"Confinements", "allowed"});
  check_case(log,
             "crushed particles with quadratic cells",
             "subsection Discretization\n set Polynomial degree = 2\nend\n"
             "subsection Solver\n subsection Explicit\n  set Crushed "
             "particles = true\n end\nend",
             {"Solver/Explicit/Crushed particles", "Polynomial degree = 1"});
  check_case(log,
             "missing include",
             "include nowhere.prm",
             {"nowhere.prm", "cannot open"});
  check_case(log,
             "missing parameter file",
             "",
             {"cannot open parameter file", "missing.prm"},
             "missing.prm");
  check_case(log, "bad command line", "", {"usage"}, "--frobnicate bad.prm");
  return log.exit_code();
}
