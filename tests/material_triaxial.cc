// Drucker-Prager at one material point on triaxial compression paths,
// against the closed forms of verification-formulas.md: the elastic slope,
// the yield stress, the post-yield slope E H/(E + H) and the plastic strain
// ratios set by the dilation angle; and the outer-cone match to
// Mohr-Coulomb (sigma_1 = Kp sigma_3 + sigma_c) with cohesion input.
#include <rockcut/material/rock_material.h>
#include <rockcut/material/triaxial_driver.h>

#include "rockcut_tests.h"

using namespace rockcut;

namespace
{
  material::MaterialParameters
  make_parameters(const double phi_deg,
                  const double psi_deg,
                  const bool   cohesion)
  {
    material::MaterialParameters p;
    p.elasticity.youngs_modulus = 30e9;
    p.elasticity.poisson_ratio  = 0.25;
    p.yield.friction_angle      = phi_deg * M_PI / 180;
    p.yield.dilation_angle      = psi_deg * M_PI / 180;
    p.yield.surface             = material::YieldSurface::drucker_prager;
    p.yield.match               = material::ConeMatch::outer;
    p.yield.strength_input      = cohesion ? material::StrengthInput::cohesion :
                                             material::StrengthInput::ucs;
    // Linear hardening: strength(eps_p) = s0 + 5 GPa eps_p up to eps_p = 0.1.
    const double s0   = cohesion ? 15e6 : 50e6;
    p.hardening.table = {{0.0, s0}, {0.1, s0 + 0.1 * 5e9}};
    return p;
  }

  void
  check_path(rockcut_tests::Log &log,
             const double        phi_deg,
             const double        psi_deg,
             const double        confinement)
  {
    const auto   parameters = make_parameters(phi_deg, psi_deg, false);
    const auto   law        = material::make_drucker_prager(parameters);
    const double E          = parameters.elasticity.youngs_modulus;
    const double H          = 5e9;
    const double tan_beta   = law.cone().tan_beta;
    const double tan_psi    = law.cone().tan_psi;
    const double d          = (1 - tan_beta / 3) * 50e6;
    const double s3         = confinement;
    const double s1_yield = (s3 * (3 + 2 * tan_beta) + 3 * d) / (3 - tan_beta);

    const auto path =
      material::TriaxialDriver(
        material::RockLaw(
          std::make_shared<material::DruckerPragerPlasticity>(law)))
        .run(confinement, 0.01, 2000);
    const std::string tag = "phi " + rockcut_tests::rounded(phi_deg) + " psi " +
                            rockcut_tests::rounded(psi_deg) + " sigma_3 " +
                            rockcut_tests::rounded(confinement / 1e6) + " MPa";
    // Elastic slope from the first increment.
    const double elastic_slope = (path[1].axial_stress - path[0].axial_stress) /
                                 (path[1].axial_strain - path[0].axial_strain);
    log.check_relative(tag + ": elastic slope = E", elastic_slope, E, 1e-10);

    // Yield: the axial stress where plastic flow starts, found on the
    // elastic line; and the last elastic / first plastic points bracket it.
    unsigned int first_plastic = 0;
    while (path[first_plastic].return_type == material::ReturnType::elastic)
      ++first_plastic;
    log.check(tag + ": yield bracketed by the path",
              path[first_plastic - 1].axial_stress <= s1_yield * (1 + 1e-12) &&
                path[first_plastic].axial_stress >= s1_yield * (1 - 1e-12),
              "(" + std::to_string(path[first_plastic - 1].axial_stress) + " " +
                std::to_string(path[first_plastic].axial_stress) + " " +
                std::to_string(s1_yield) + ")");
    // Back-extrapolate the plastic branch to the elastic line.
    const auto  &a = path[first_plastic + 10];
    const auto  &b = path[first_plastic + 20];
    const double plastic_slope =
      (b.axial_stress - a.axial_stress) / (b.axial_strain - a.axial_strain);
    log.check_relative(tag + ": post-yield slope = E H/(E + H)",
                       plastic_slope,
                       E * H / (E + H),
                       1e-8);
    const double intercept_strain =
      (a.axial_stress - plastic_slope * a.axial_strain - s3) /
      (E - plastic_slope);
    log.check_relative(tag + ": yield stress = closed form",
                       s3 + E * intercept_strain,
                       s1_yield,
                       1e-8);

    // Plastic strain ratios (compression positive axial plastic strain).
    const double de1 =
      -(b.state.plastic_strain[0][0] - a.state.plastic_strain[0][0]);
    const double de3 =
      -(b.state.plastic_strain[1][1] - a.state.plastic_strain[1][1]);
    const double dev =
      -(trace(b.state.plastic_strain) - trace(a.state.plastic_strain));
    log.check_relative(tag + ": lateral/axial plastic strain",
                       de3 / de1,
                       -(0.5 + tan_psi / 3) / (1 - tan_psi / 3),
                       1e-8);
    if (psi_deg > 0)
      log.check_relative(tag + ": volumetric/axial plastic strain",
                         dev / de1,
                         -tan_psi / (1 - tan_psi / 3),
                         1e-8);
    log.check_relative(tag +
                         ": equivalent plastic strain = axial plastic strain",
                       b.state.equivalent_plastic_strain -
                         a.state.equivalent_plastic_strain,
                       de1,
                       1e-8);
  }

  void
  check_mohr_coulomb(rockcut_tests::Log &log, const double phi_deg)
  {
    const auto   parameters = make_parameters(phi_deg, 0, true);
    const auto   law        = material::make_drucker_prager(parameters);
    const double phi        = phi_deg * M_PI / 180;
    const double Kp         = (1 + std::sin(phi)) / (1 - std::sin(phi));
    const double sigma_c    = 2 * 15e6 * std::cos(phi) / (1 - std::sin(phi));
    for (const double s3 : {0.0, 10e6, 30e6})
      {
        const auto path =
          material::TriaxialDriver(
            material::RockLaw(
              std::make_shared<material::DruckerPragerPlasticity>(law)))
            .run(s3, 0.01, 4000);
        unsigned int k = 0;
        while (path[k].return_type == material::ReturnType::elastic)
          ++k;
        // Linear interpolation to F = 0 between the last elastic and the
        // first plastic point is exact on the elastic line.
        const double elastic_end = path[k - 1].axial_stress;
        const double strain_step =
          path[k].axial_strain - path[k - 1].axial_strain;
        const double expected = Kp * s3 + sigma_c;
        log.check("MC outer match phi " + rockcut_tests::rounded(phi_deg) +
                    ", sigma_3 " + rockcut_tests::rounded(s3 / 1e6) +
                    " MPa: yield at Kp sigma_3 + sigma_c",
                  elastic_end <= expected + 1e-6 &&
                    expected <= elastic_end + 30e9 * strain_step,
                  "(" + std::to_string(elastic_end) + " vs " +
                    std::to_string(expected) + ")");
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log                       log;
  for (const double phi : {0.0, 30.0})
    for (const double psi : {0.0, 10.0})
      if (psi <= phi)
        for (const double s3 : {0.0, 20e6})
          check_path(log, phi, psi, s3);
  check_path(log, 30, 30, 20e6);
  check_mohr_coulomb(log, 30);
  return log.exit_code();
}
