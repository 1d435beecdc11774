// Energy regularisation at one material point. Uniaxial tension with the
// Rankine cut-off (on a rock whose pyramid the tension test does not reach,
// which isolates the damage law): the peak stress is f_t, the work is G_t per
// unit crack area (crack band, L_e times the work) or G_t/L per unit volume
// with a fixed length L, within 2 % for element lengths that differ by a factor
// of 8, and after the failure strain only the capped residual is left. Under a
// lateral confinement p the crack starts only when the axial stress has risen
// by p + f_t, and the point fails (an open crack) only once D is at its cap.
// Uniaxial compression with the Mohr-Coulomb softening: the post-peak work
// per unit volume is sigma_c De_0/2 (the strength falls linearly to zero
// over De_0, the friction does not enter at zero confinement).
#include <rockcut/material/rock_material.h>
#include <rockcut/material/triaxial_driver.h>
#include <rockcut/solver/erosion.h>

#include "rockcut_tests.h"

using namespace rockcut;

namespace
{
  const double f_t = 5e6, g_t = 10;

  /**
   * A Mohr-Coulomb rock with softening and the tension cut-off; with
   * @p stiff_strength its strength is so high (and E so low) that the
   * effective stress of a tension test stays below the pyramid up to the
   * failure strain, which isolates the damage law.
   */
  material::MaterialParameters
  make_parameters(const double regularisation_length,
                  const bool   stiff_strength = false)
  {
    material::MaterialParameters p;
    p.elasticity.youngs_modulus = stiff_strength ? 1e9 : 50e9;
    p.elasticity.poisson_ratio  = 0.25;
    p.yield.surface             = material::YieldSurface::mohr_coulomb;
    p.yield.friction_angle      = 30 * M_PI / 180;
    p.yield.dilation_angle      = 10 * M_PI / 180;
    p.yield.strength_input      = material::StrengthInput::ucs;
    p.hardening.table           = {{0.0, 60e6}, {0.002, 100e6}};
    if (stiff_strength)
      p.hardening.table = {{0.0, 1e9}};
    p.softening.enabled                    = true;
    p.softening.residual_strength          = 0;
    p.softening.residual_friction_angle    = 25 * M_PI / 180;
    p.softening.softening_strain           = 0.05;
    p.damage.enabled                       = true;
    p.damage.max_damage                    = stiff_strength ? 0.999 : 0.99;
    p.damage.tensile_strength              = f_t;
    p.damage.tensile_fracture_energy       = g_t;
    p.damage.tensile_regularisation_length = regularisation_length;
    return p;
  }

  /** The work of a path, trapezoidal, per unit volume. */
  double
  axial_work(const std::vector<material::TriaxialPoint> &path,
             const unsigned int                          from = 1)
  {
    double work = 0;
    for (unsigned int k = from; k < path.size(); ++k)
      {
        const auto &a = path[k - 1], &b = path[k];
        work += 0.5 * (a.axial_stress + b.axial_stress) *
                (b.axial_strain - a.axial_strain);
      }
    return work;
  }

  /**
   * Work per unit area of a uniaxial tension test (crack band), or per unit
   * volume with a fixed @p regularisation_length.
   */
  void
  check_tension(rockcut_tests::Log &log,
                const double        element_length,
                const double        regularisation_length = 0)
  {
    const auto law =
      material::make_rock_law(make_parameters(regularisation_length, true));
    const double length =
      regularisation_length > 0 ? regularisation_length : element_length;
    const double eps_f = 2 * g_t / (f_t * length);
    const auto   path =
      material::TriaxialDriver(law, element_length).run(0, -1.1 * eps_f, 20000);
    double peak = 0;
    for (const auto &point : path)
      peak = std::max(peak, -point.axial_stress);
    const double      work = axial_work(path);
    const std::string tag =
      "tension, L_e " + rockcut_tests::rounded(element_length * 1e3) + " mm";
    if (regularisation_length > 0)
      {
        log.check_relative(tag + ", L " + rockcut_tests::rounded(length * 1e3) +
                             " mm: int sigma d eps = G_t/L",
                           work,
                           g_t / length,
                           0.02);
        return;
      }
    log.check_relative(tag + ": peak stress = f_t", peak, f_t, 2e-3);
    log.check_relative(tag + ": L_e int sigma d eps = G_t",
                       work * element_length,
                       g_t,
                       0.02);
    // Past eps_f only the capped residual (1 - D_max) E eps is left.
    log.check_relative(tag + ": after eps_f the stress is (1 - D_max) E eps",
                       -path.back().axial_stress,
                       (1 - 0.999) * 1e9 * 1.1 * eps_f,
                       1e-6);
  }

  /**
   * Extension under the lateral confinement p: the axial stress rises from
   * -p to f_t before the crack softens; the point fails as an open crack
   * once the damage is at its cap, not before.
   */
  void
  check_confined_tension(rockcut_tests::Log &log, const double p)
  {
    const double length = 0.15e-3;
    const auto   law    = material::make_rock_law(make_parameters(length));
    const double eps_f  = 2 * g_t / (f_t * length);
    // Strains count from the confined state: the crack needs (p + f_t)/E
    // more, then the failure strain.
    const double extension = (p + f_t) / 50e9 + 1.2 * eps_f;
    const auto   path =
      material::TriaxialDriver(law, length).run(p, -extension, 20000);
    double                    peak          = -1e300;
    unsigned int              first_failure = path.size();
    solver::ErosionParameters erosion;
    for (unsigned int k = 0; k < path.size(); ++k)
      {
        peak = std::max(peak, -path[k].axial_stress);
        if (first_failure == path.size() &&
            solver::point_failure(path[k].state, erosion, 0.99) ==
              solver::FailureMode::crack)
          first_failure = k;
      }
    const std::string tag =
      "tension under " + rockcut_tests::rounded(p / 1e6) + " MPa";
    log.check_relative(tag + ": the crack starts at sigma_1 = +f_t",
                       peak,
                       f_t,
                       2e-3);
    log.check(tag + ": the point fails as an open crack",
              first_failure < path.size(),
              "(no failure)");
    if (first_failure < path.size())
      log.check(tag + ": not before the damage reaches its cap",
                path[first_failure].state.damage.damage >= 0.99 * (1 - 1e-6) &&
                  (first_failure == 0 ||
                   path[first_failure - 1].state.damage.damage < 0.99),
                "(D = " +
                  rockcut_tests::rounded(
                    path[first_failure].state.damage.damage) +
                  ")");
  }

  /**
   * Compression to past the peak under a lateral tension t below f_t: the
   * dilatant shear extends the point laterally while the major stress is
   * +t, but that is no crack opening, so the tensile history stays below
   * f_t/E and no damage grows.
   */
  void
  check_compression_under_lateral_tension(rockcut_tests::Log &log,
                                          const double        t)
  {
    const double length = 0.15e-3;
    const auto   law    = material::make_rock_law(make_parameters(length));
    const auto path = material::TriaxialDriver(law, length).run(-t, 0.02, 4000);
    double     max_kappa = 0, max_damage = 0, max_plastic = 0;
    for (const auto &point : path)
      {
        max_kappa  = std::max(max_kappa, point.state.damage.tensile_kappa);
        max_damage = std::max(max_damage, point.state.damage.damage);
        max_plastic =
          std::max(max_plastic, point.state.equivalent_plastic_strain);
      }
    const std::string tag = "compression under a lateral tension of " +
                            rockcut_tests::rounded(t / 1e6) + " MPa";
    log.check(tag + ": the point yields",
              max_plastic > 0.01,
              "(kappa " + rockcut_tests::rounded(max_plastic) + ")");
    log.check(tag + ": the tensile history stays below f_t/E",
              max_kappa < f_t / 50e9,
              "(kappa_t E/f_t = " +
                rockcut_tests::rounded(max_kappa * 50e9 / f_t) + ")");
    log.check(tag + ": no tensile damage",
              max_damage == 0,
              "(D = " + rockcut_tests::rounded(max_damage) + ")");
  }

  /** Post-peak work of uniaxial compression = sigma_c De_0 / 2. */
  void
  check_compression(rockcut_tests::Log &log)
  {
    const auto   parameters = make_parameters(0.15e-3);
    const auto   law        = material::make_rock_law(parameters);
    const double de_0       = parameters.softening.softening_strain;
    const auto   path =
      material::TriaxialDriver(law).run(0, 0.004 + 0.97 * de_0, 20000);
    // From the end of the table on: the work on the plastic strain.
    unsigned int start = 0;
    while (path[start].state.equivalent_plastic_strain < 0.002)
      ++start;
    double work = 0;
    for (unsigned int k = start + 1; k < path.size(); ++k)
      {
        const auto &a = path[k - 1], &b = path[k];
        work += 0.5 * (a.axial_stress + b.axial_stress) *
                (b.state.equivalent_plastic_strain -
                 a.state.equivalent_plastic_strain);
      }
    // Up to 97 % of the softening: sigma_c De_0 (1 - 0.03^2)/2.
    const double expected = 100e6 * de_0 * (1 - 0.03 * 0.03) / 2;
    log.check_relative(
      "compression: post-peak work per volume = sigma_c De_0/2 (to 97 %)",
      work,
      expected,
      0.01);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log                       log;
  for (const double element_length : {0.05e-3, 0.1e-3, 0.4e-3})
    check_tension(log, element_length);
  for (const double element_length : {0.05e-3, 0.4e-3})
    check_tension(log, element_length, 0.2e-3);
  check_confined_tension(log, 20.684e6);
  check_compression_under_lateral_tension(log, 0.2 * f_t);
  check_compression(log);
  return log.exit_code();
}
