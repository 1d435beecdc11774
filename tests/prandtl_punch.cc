// Prandtl's problem: a smooth rigid flat punch pressed into a weightless
// plane-strain block (half model, symmetry at x = 0), through rockcut's
// contact. The limit pressure must be
//   (2 + pi) c            for von Mises matched in plane strain (3 %),
//   c Nc, Nc = 14.83      for the Mohr-Coulomb surface with phi = 20 deg and
//                         associated flow (5 %),
//   c Nc + p Nq, Nq = 6.40 for the same with the surcharge p = 3000 psi on
//                         the free surface (the confining pressure, with the
//                         geostatic initial stress; 5 %),
// with Q2 elements, which do not lock under isochoric plastic flow, and
// (without surcharge) with the cutting meshes' Q1 elements with the mean
// dilatation (B-bar), which do not lock either. The
// contact pressure rockcut reports is the excess over the confining
// pressure, so the punch pressure is that plus p.
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/solver/simulator.h>

#include "rockcut_tests.h"

using namespace rockcut;

namespace
{
  /** A case: the surface, its angle, cohesion, stiffness and surcharge. */
  struct Punch
  {
    std::string  surface;
    double       phi_deg;
    double       cohesion;
    double       youngs_modulus;
    double       surcharge;
    double       depth_mm;
    unsigned int steps;
    /** Q1 (with or without the mean dilatation) instead of Q2. */
    bool linear = false;
    bool b_bar  = false;
    /** Groove (punch-band) refinement levels. */
    unsigned int levels = 2;
  };

  std::string
  punch_parameters(const Punch &punch)
  {
    const auto number = [](const double v) { return std::to_string(v); };
    return R"(
set Dimension = 2
subsection Rock sample
  set Length = 8 mm
  set Height = 5 mm
  set Width = 1 mm
  set Coarse cell size = 0.5 mm
end
subsection Mesh refinement
  set Groove refinement levels = )" +
           std::to_string(punch.levels) + R"(
  set Band margin = 2.5 mm
  set Band depth margin = 2.5 mm
  set Contact refinement levels = 1
  set Contact refinement radius = 1.3 mm
end
subsection Obstacle
  set Type = flat punch
  set Contact direction = vertical
  set Punch half width = 1 mm
  set Punch height = 1 mm
  set Position x = 0 mm
  set Indentation depth = )" +
           number(punch.depth_mm) + R"( mm
end
subsection Material
  subsection Elasticity
    set Young's modulus = )" +
           number(punch.youngs_modulus) + R"(
    set Poisson's ratio = 0.3
  end
  subsection Yield
    set Surface = )" +
           punch.surface + R"(
    set Friction angle = )" +
           number(punch.phi_deg) + R"( deg
    set Dilation angle = )" +
           number(punch.phi_deg) + R"( deg
    set Cone match = plane strain
    set Strength input = cohesion
  end
  subsection Hardening
    set Table = 0 : )" +
           number(punch.cohesion) + R"(
  end
end
subsection Boundary conditions
  set Confining pressure = )" +
           number(punch.surcharge) + R"(
  set Geostatic initial stress = true
  set Left and right faces = roller
end
subsection Contact
  set Search margin = 0.5 mm
  set Friction coefficient = 0
end
subsection Discretization
  set Polynomial degree = )" +
           std::string(punch.linear ? "1" : "2") + R"(
  set Mean dilatation = )" +
           std::string(punch.b_bar ? "true" : "false") + R"(
end
subsection Loading
  set Indentation steps = )" +
           std::to_string(punch.steps) + R"(
end
subsection Solver
  set Linear solver = direct
end
subsection Output
  set Visualization format = none
end
)";
  }

  /** The limit pressure of a case (its last step): punch force plus p. */
  double
  limit_pressure(const Punch &punch, double *previous = nullptr)
  {
    const RunParameters parameters =
      read_run_parameters_from_string(punch_parameters(punch));
    const solver::RunResult result =
      solver::run_simulation(parameters, MPI_COMM_WORLD, false);
    // Force per unit length on the half punch of half-width b = 1 mm; the
    // 2D forces are scaled by the width, 1 mm; plus the surcharge.
    const double b          = 1e-3;
    const auto  &steps_done = result.steps;
    const auto   pressure   = [&](const unsigned int k) {
      return steps_done[k].normal_force / (1e-3 * b) + punch.surcharge;
    };
    if (previous)
      *previous = pressure(steps_done.size() - 2);
    return pressure(steps_done.size() - 1);
  }

  /** Run a case and check its limit pressure against @p expected. */
  void
  check_punch(rockcut_tests::Log &log,
              const Punch        &punch,
              const double        expected,
              const double        tolerance)
  {
    double            previous = 0;
    const double      last     = limit_pressure(punch, &previous);
    const std::string tag =
      punch.surface +
      (punch.linear ? (punch.b_bar ? ", Q1 B-bar" : ", Q1") : ", Q2") +
      ", phi " + rockcut_tests::rounded(punch.phi_deg) + " deg, p " +
      rockcut_tests::rounded(punch.surcharge / 1e6) + " MPa";
    log.line(tag + ": limit pressure / c = " +
             rockcut_tests::rounded(last / punch.cohesion) + ", closed form " +
             rockcut_tests::rounded(expected / punch.cohesion));
    log.check(tag + ": load-displacement curve has flattened (last step < 1 %)",
              std::abs(last - previous) <= 0.01 * last);
    log.check_relative(tag + ": limit pressure = closed form",
                       last,
                       expected,
                       tolerance);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log                       log;
  check_punch(log,
              {"drucker prager", 0, 1e6, 1e9, 0, 0.05, 25},
              (2 + M_PI) * 1e6,
              0.03);
  const double phi = 20 * M_PI / 180;
  const double Nq =
    std::exp(M_PI * std::tan(phi)) * std::pow(std::tan(M_PI / 4 + phi / 2), 2);
  const double Nc = (Nq - 1) / std::tan(phi);
  check_punch(log, {"mohr coulomb", 20, 1e6, 1e9, 0, 0.2, 40}, Nc * 1e6, 0.05);
  const double p = 3000 * 6894.757293168, c = 10e6;
  check_punch(log,
              {"mohr coulomb", 20, c, 20e9, p, 0.2, 40},
              c * Nc + p * Nq,
              0.05);
  // The cutting meshes' element, Q1, with the mean dilatation; without
  // it the same mesh locks (a higher limit load).
  check_punch(log,
              {"mohr coulomb", 20, 1e6, 1e9, 0, 0.2, 40, true, true, 3},
              Nc * 1e6,
              0.05);
  const double locked =
    limit_pressure({"mohr coulomb", 20, 1e6, 1e9, 0, 0.2, 40, true, false});
  const double unlocked =
    limit_pressure({"mohr coulomb", 20, 1e6, 1e9, 0, 0.2, 40, true, true});
  log.line("Q1 limit pressure / c on the coarser mesh: " +
           rockcut_tests::rounded(locked / 1e6) + " pointwise, " +
           rockcut_tests::rounded(unlocked / 1e6) + " mean dilatation");
  log.check("Q1: the mean dilatation lowers the locked limit load",
            unlocked < locked && unlocked > Nc * 1e6);
  return log.exit_code();
}
