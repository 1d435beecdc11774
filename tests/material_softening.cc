// The shipped Carthage limestone law (prm/carthage_limestone.prm) at one
// material point, against closed forms:
//  - triaxial peak sigma_1 = UCS + K_p sigma_3 at 0, 20.7 and 50 MPa (2 %);
//  - the residual on the residual friction line K_p,r sigma_3 + sigma_r (2 %);
//  - the ductility (strain to half the drop) rising with the confinement;
//  - the dilatancy dying out (critical state) and no tensile damage in
//    compression;
//  - no removal (erosion criteria of prm/paper_fem_2d.prm) up to 30 % axial
//    strain under 20.7 MPa;
//  - simple shear under a normal stress of 20.7 MPa: crushed rock flows with
//    its major stress compressive and its tensile damage and history 0;
//  - plane strain: the steady strength is Mohr-Coulomb's for psi = 25 deg
//    and psi = 0 (no plane-strain locking).
#include <rockcut/config.h>
#include <rockcut/material/triaxial_driver.h>
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/solver/erosion.h>

#include "rockcut_tests.h"

#include "material_point_driver.h"

using namespace rockcut;
using namespace dealii;

namespace
{
  const double p_3000 = 3000 * 6894.757293168;

  RunParameters
  shipped(const std::string &file)
  {
    return read_run_parameters_from_string(
      "include " + std::string(ROCKCUT_SOURCE_DIR) + "/prm/" + file + "\n");
  }

  double
  kp(const double phi)
  {
    return (1 + std::sin(phi)) / (1 - std::sin(phi));
  }

  /** Peaks, residuals and ductility in triaxial compression. */
  void
  check_triaxial(rockcut_tests::Log                 &log,
                 const material::MaterialParameters &m,
                 const solver::ErosionParameters    &erosion)
  {
    const auto   law                = material::make_rock_law(m);
    const double ucs                = m.hardening.table.back().second;
    const double phi_r              = m.softening.residual_friction_angle;
    double       previous_ductility = 0;
    for (const double s3 : {0.0, p_3000, 50e6})
      {
        const std::string tag =
          "sigma_3 " + rockcut_tests::rounded(s3 / 1e6) + " MPa";
        // Unconfined, the strength falls to zero and the point snaps back
        // near the end: that test stops once half the drop is passed.
        const auto path =
          material::TriaxialDriver(law).run(s3, s3 > 0 ? 1.0 : 0.115, 4000);
        double peak = 0, max_damage = 0;
        for (const auto &point : path)
          {
            peak       = std::max(peak, point.axial_stress);
            max_damage = std::max(max_damage, point.state.damage.damage);
          }
        log.check_relative(tag + ": peak sigma_1 = UCS + K_p sigma_3",
                           peak,
                           ucs + kp(m.yield.friction_angle) * s3,
                           0.02);
        log.check_below(tag + ": no tensile damage in compression",
                        max_damage,
                        0);
        // Where the strength has fallen half-way to the residual.
        const double residual = kp(phi_r) * s3 + m.softening.residual_strength;
        unsigned int k        = 0;
        while (k + 1 < path.size() &&
               !(path[k].axial_stress < 0.5 * (peak + residual) &&
                 path[k].state.equivalent_plastic_strain >
                   m.hardening.table.back().first))
          ++k;
        const double ductility = path[k].state.equivalent_plastic_strain;
        log.check(tag + ": ductility rises with the confinement",
                  ductility > previous_ductility,
                  "(" + rockcut_tests::rounded(ductility) + " after " +
                    rockcut_tests::rounded(previous_ductility) + ")");
        previous_ductility = ductility;
        if (s3 > 0)
          log.check_relative(tag + ": residual = K_p,r sigma_3 + sigma_r",
                             path.back().axial_stress,
                             residual,
                             0.02);
        const auto  &a = path[path.size() - 2], &b = path.back();
        const double dilatancy = (b.volumetric_strain - a.volumetric_strain) /
                                 (b.axial_strain - a.axial_strain);
        if (s3 > 0)
          log.check_below(tag + ": critical state, |d eps_v/d eps_a| < 1e-3",
                          std::abs(dilatancy),
                          1e-3);
        if (std::abs(s3 - p_3000) < 1)
          {
            bool removed = false;
            for (const auto &point : path)
              removed |= point.axial_strain <= 0.3 &&
                         solver::point_failure(point.state,
                                               erosion,
                                               m.damage.max_damage) !=
                           solver::FailureMode::none;
            log.check(tag + ": no removal up to 30 % axial strain", !removed);
          }
      }
  }

  /**
   * Simple shear under a normal stress p. Crushed rock (fully softened,
   * cohesionless) stays compressive, so its tensile damage and history stay
   * 0 while it flows. (Intact rock at 20.7 MPa turns tensile in simple
   * shear while still elastic: its cohesion outweighs the confinement and
   * the Mohr circle crosses zero before the peak. Its compressive shear is
   * checked in triaxial compression instead.)
   */
  void
  check_simple_shear(rockcut_tests::Log                 &log,
                     const material::MaterialParameters &m,
                     const double                        p)
  {
    const auto                   law = material::make_rock_law(m);
    material::MaterialPointState crushed;
    crushed.equivalent_plastic_strain = 2.0;
    crushed.softening                 = 1;
    const std::string tag =
      "simple shear under " + rockcut_tests::rounded(p / 1e6) + " MPa";
    {
      const auto path =
        rockcut_tests::simple_shear(law, crushed, p, 0.05, 1000);
      double kappa = 0, damage = 0, major = -1e300;
      for (const auto &point : path)
        {
          kappa  = std::max(kappa, point.response.state.damage.tensile_kappa);
          damage = std::max(damage, point.response.state.damage.damage);
          major  = std::max(major, eigenvalues(point.response.stress)[0]);
        }
      const double flow = path.back().response.state.equivalent_plastic_strain -
                          crushed.equivalent_plastic_strain;
      log.check(tag + ", crushed rock: it flows",
                flow > 0.01,
                "(plastic strain " + rockcut_tests::rounded(flow) + ")");
      log.check_below(
        tag + ", crushed rock: the major stress stays compressive", major, 0);
      log.check_below(tag + ", crushed rock: tensile damage stays 0",
                      damage,
                      0);
      log.check_below(tag + ", crushed rock: tensile history stays 0",
                      kappa,
                      0);
    }
  }

  /** Plane strain compression: the steady strength is Mohr-Coulomb's. */
  void
  check_plane_strain(rockcut_tests::Log          &log,
                     material::MaterialParameters m,
                     const double                 psi_deg)
  {
    m.softening.enabled    = false;
    m.yield.dilation_angle = psi_deg * M_PI / 180;
    const auto law         = material::make_rock_law(m);
    for (const double s3 : {0.0, p_3000})
      {
        // eps_xx prescribed, sigma_yy = -s3 held, eps_zz = 0.
        rockcut_tests::MixedDriver driver(
          law,
          -s3 * unit_symmetric_tensor<3>(),
          {false, true, false, true, true, true});
        SymmetricTensor<2, 3> strain, stress;
        strain[0][0]           = -0.05;
        stress[1][1]           = -s3;
        const auto        path = driver.run(strain, stress, 500);
        const auto       &end  = path.back().response.stress;
        const std::string tag =
          "plane strain, psi " + rockcut_tests::rounded(psi_deg) +
          " deg, sigma_3 " + rockcut_tests::rounded(s3 / 1e6) + " MPa";
        log.check_relative(tag + ": strength = UCS + K_p sigma_3",
                           -end[0][0],
                           m.hardening.table.back().second +
                             kp(m.yield.friction_angle) * s3,
                           0.01);
        log.check(tag + ": sigma_zz is the intermediate stress",
                  -end[2][2] >= s3 - 1 && -end[2][2] <= -end[0][0] + 1,
                  "(sigma_zz " + rockcut_tests::rounded(end[2][2] / 1e6) +
                    " MPa)");
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log                       log;
  const auto rock = shipped("carthage_limestone.prm").material;
  const auto cut  = shipped("paper_fem_2d.prm");
  log.check("the cut uses the shipped rock",
            cut.material.softening.softening_strain ==
                rock.softening.softening_strain &&
              cut.material.yield.friction_angle == rock.yield.friction_angle);
  check_triaxial(log, rock, cut.erosion);
  check_simple_shear(log, rock, p_3000);
  check_plane_strain(log, rock, 25);
  check_plane_strain(log, rock, 0);
  return log.exit_code();
}
