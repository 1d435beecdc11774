// Damage regularisation by fracture energy at one material point: in
// uniaxial compression the ductile damage dissipates G_f per unit crack area
// after initiation (L_e times the integral of sigma d eps_p), and in
// uniaxial tension the Rankine cut-off dissipates G_t per unit crack area
// (L_e times the whole work), both within 2 % for element lengths that
// differ by a factor of 8, linear and exponential softening. Also checks
// that damage starts at the midpoint stress between yield and ultimate, and
// that D reaches D_max and stays capped. With a fixed 'Regularisation
// length' L the energy per unit volume after initiation is G_f/L, and with
// the tension cut-off's own L the tensile work per unit volume G_t/L,
// whatever the element length.
#include <rockcut/material/rock_material.h>
#include <rockcut/material/triaxial_driver.h>

#include "rockcut_tests.h"

using namespace rockcut;

namespace
{
  material::MaterialParameters
  make_parameters(const material::DamageEvolution evolution,
                  const double                    tensile_strength)
  {
    material::MaterialParameters p;
    p.elasticity.youngs_modulus = 50e9;
    p.elasticity.poisson_ratio  = 0.25;
    p.yield.friction_angle      = 30 * M_PI / 180;
    p.yield.dilation_angle      = 10 * M_PI / 180;
    p.yield.match               = material::ConeMatch::outer;
    p.yield.strength_input      = material::StrengthInput::ucs;
    // sigma_y0 = 60 MPa, sigma_u = 100 MPa: damage starts at 80 MPa, at
    // eps_p = 0.001.
    p.hardening.table                = {{0.0, 60e6}, {0.002, 100e6}};
    p.damage.enabled                 = true;
    p.damage.evolution               = evolution;
    p.damage.fracture_energy         = 100;
    p.damage.max_damage              = 0.999;
    p.damage.tensile_strength        = tensile_strength;
    p.damage.tensile_fracture_energy = 10;
    return p;
  }

  /** Energy per unit area dissipated after initiation in compression. */
  void
  check_compression(rockcut_tests::Log             &log,
                    const material::DamageEvolution evolution,
                    const double                    element_length,
                    const double                    regularisation_length = 0)
  {
    auto parameters                         = make_parameters(evolution, 0);
    parameters.damage.regularisation_length = regularisation_length;
    const auto   law = material::make_rock_law(parameters);
    const double g_f = 100;
    const double length =
      regularisation_length > 0 ? regularisation_length : element_length;
    const double u_end =
      (evolution == material::DamageEvolution::linear ? 2.2 : 9.0) * g_f / 80e6;
    const double strain_end = 0.0025 + u_end / length;
    const auto   path =
      material::TriaxialDriver(law, element_length).run(0, strain_end, 40000);
    double energy = 0, initiation_stress = -1, final_damage = 0;
    for (unsigned int k = 1; k < path.size(); ++k)
      {
        const auto &a = path[k - 1], &b = path[k];
        if (b.state.damage.ductile_damage > 0 && initiation_stress < 0)
          initiation_stress = a.axial_stress;
        if (b.state.damage.initiated)
          energy +=
            0.5 * (a.axial_stress + b.axial_stress) *
            -(b.state.plastic_strain[0][0] - a.state.plastic_strain[0][0]);
        final_damage = b.state.damage.damage;
      }
    const std::string tag =
      std::string(evolution == material::DamageEvolution::linear ?
                    "linear" :
                    "exponential") +
      ", L_e " + rockcut_tests::rounded(element_length * 1e3) + " mm";
    if (regularisation_length > 0)
      {
        log.check_relative(tag + ", L " + rockcut_tests::rounded(length * 1e3) +
                             " mm: int sigma d eps_p after initiation = G_f/L",
                           energy,
                           g_f / length,
                           0.02);
        return;
      }
    log.check_relative(tag + ": damage starts at the midpoint stress 80 MPa",
                       initiation_stress,
                       80e6,
                       2e-3);
    log.check_relative(tag + ": L_e int sigma d eps_p after initiation = G_f",
                       energy * element_length,
                       g_f,
                       0.02);
    log.check_relative(tag + ": D reaches D_max and is capped there",
                       final_damage,
                       0.999,
                       1e-12);
  }

  /**
   * Work per unit area of a uniaxial tension test with the cut-off (crack
   * band), or per unit volume with a fixed @p regularisation_length.
   */
  void
  check_tension(rockcut_tests::Log &log,
                const double        element_length,
                const double        regularisation_length = 0)
  {
    // The cone yields in tension long before the crack band has opened;
    // ductile damage initiated at the ultimate strength with a very large
    // G_f keeps it out of this test.
    auto parameters = make_parameters(material::DamageEvolution::linear, 5e6);
    parameters.damage.initiation_fraction           = 1;
    parameters.damage.fracture_energy               = 1e9;
    parameters.damage.tensile_regularisation_length = regularisation_length;
    const auto   law = material::make_rock_law(parameters);
    const double g_t = 10;
    const double length =
      regularisation_length > 0 ? regularisation_length : element_length;
    const double eps_f = 2 * g_t / (5e6 * length);
    const auto   path =
      material::TriaxialDriver(law, element_length).run(0, -1.1 * eps_f, 20000);
    double work = 0, peak = 0;
    for (unsigned int k = 1; k < path.size(); ++k)
      {
        const auto &a = path[k - 1], &b = path[k];
        work += 0.5 * (a.axial_stress + b.axial_stress) *
                (b.axial_strain - a.axial_strain);
        peak = std::max(peak, -b.axial_stress);
      }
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
    log.check_relative(tag + ": peak stress = f_t", peak, 5e6, 2e-3);
    log.check_relative(tag + ": L_e int sigma d eps = G_t",
                       work * element_length,
                       g_t,
                       0.02);
    log.check_below(tag + ": stress falls below 1 % of f_t after eps_f",
                    std::abs(path.back().axial_stress),
                    1e-2 * 5e6);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log                       log;
  for (const auto evolution : {material::DamageEvolution::linear,
                               material::DamageEvolution::exponential})
    for (const double element_length : {0.05e-3, 0.1e-3, 0.4e-3})
      check_compression(log, evolution, element_length);
  for (const double element_length : {0.05e-3, 0.4e-3})
    check_compression(log,
                      material::DamageEvolution::linear,
                      element_length,
                      0.2e-3);
  for (const double element_length : {0.05e-3, 0.1e-3, 0.4e-3})
    check_tension(log, element_length);
  for (const double element_length : {0.05e-3, 0.4e-3})
    check_tension(log, element_length, 0.2e-3);
  return log.exit_code();
}
