// The consistent tangent of the Drucker-Prager return mapping against
// central finite differences of the stress: elastic, on the cone while
// hardening, on the cone near the apex, at the apex, on the perfectly
// plastic end of the table, and for non-associated flow. At a yielding
// Mohr-Coulomb point with softening, the one-sided difference tangent of
// the whole update against central differences; where tensile damage
// grows, against loading-side differences; and for both the tangent of a
// mirrored strain (the lateral shear components flipped) against the
// mirrored tangent: a symmetric cut keeps its symmetry only if the two
// agree to rounding.
#include <rockcut/material/rock_law.h>
#include <rockcut/material/rock_material.h>

#include "rockcut_tests.h"

using namespace rockcut;
using namespace dealii;

namespace
{
  material::DruckerPragerPlasticity
  make_law(const double phi_deg, const double psi_deg)
  {
    material::MaterialParameters p;
    p.elasticity.youngs_modulus = 40e9;
    p.elasticity.poisson_ratio  = 0.27;
    p.yield.friction_angle      = phi_deg * M_PI / 180;
    p.yield.dilation_angle      = psi_deg * M_PI / 180;
    p.yield.surface             = material::YieldSurface::drucker_prager;
    p.yield.match               = material::ConeMatch::outer;
    p.hardening.table           = {{0, 60e6}, {0.002, 90e6}, {0.01, 100e6}};
    return material::make_drucker_prager(p);
  }

  /**
   * Largest relative difference between tangent * e and the central
   * difference (step @p h) of the stress, for @p evaluate a map from strain
   * to a MaterialResponse; with @p loading_side the one-sided difference
   * in the direction of each component's sign instead (the loading side of
   * a growing damage).
   */
  template <typename Evaluate>
  double
  tangent_error(const Evaluate              &evaluate,
                const SymmetricTensor<2, 3> &strain,
                const double                 h,
                const bool                   loading_side = false)
  {
    const auto   response = evaluate(strain);
    const double scale    = response.tangent.norm();
    double       error    = 0;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = i; j < 3; ++j)
        {
          SymmetricTensor<2, 3> e;
          e[i][j] = loading_side && strain[i][j] < 0 ? -1 : 1;
          const SymmetricTensor<2, 3> fd =
            loading_side ?
              (evaluate(strain + h * e).stress - response.stress) / h :
              (evaluate(strain + h * e).stress -
               evaluate(strain - h * e).stress) /
                (2 * h);
          error = std::max(error, (fd - response.tangent * e).norm() / scale);
        }
    return error;
  }

  std::string
  name(const material::ReturnType type)
  {
    return type == material::ReturnType::elastic ? "elastic" :
           type == material::ReturnType::cone    ? "cone" :
                                                   "apex";
  }

  void
  check_state(rockcut_tests::Log                      &log,
              const std::string                       &label,
              const material::DruckerPragerPlasticity &law,
              const SymmetricTensor<2, 3>             &strain,
              const material::MaterialPointState      &committed,
              const material::ReturnType               expected_type)
  {
    const SymmetricTensor<2, 3> initial = -10e6 * unit_symmetric_tensor<3>();
    const auto response = law.evaluate(strain, committed, initial);
    log.check(label + ": return type " + name(expected_type),
              response.return_type == expected_type,
              "(got " + name(response.return_type) + ")");
    log.check_below(label + ": tangent vs finite differences",
                    tangent_error(
                      [&](const SymmetricTensor<2, 3> &e) {
                        return law.evaluate(e, committed, initial);
                      },
                      strain,
                      1e-9),
                    1e-5);
  }

  /** The mirror image z -> -z of a symmetric tensor. */
  SymmetricTensor<2, 3>
  mirrored(const SymmetricTensor<2, 3> &t)
  {
    SymmetricTensor<2, 3> m = t;
    m[0][2]                 = -t[0][2];
    m[1][2]                 = -t[1][2];
    return m;
  }

  /** The mirror image z -> -z of a fourth-order tensor. */
  SymmetricTensor<4, 3>
  mirrored(const SymmetricTensor<4, 3> &t)
  {
    const double          sign[3] = {1, 1, -1};
    SymmetricTensor<4, 3> m;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int j = i; j < 3; ++j)
        for (unsigned int k = 0; k < 3; ++k)
          for (unsigned int l = k; l < 3; ++l)
            m[i][j][k][l] =
              sign[i] * sign[j] * sign[k] * sign[l] * t[i][j][k][l];
    return m;
  }

  /**
   * A point whose damage grows in this increment: its difference tangent
   * against central differences, and against the tangent of its mirror
   * image.
   */
  /**
   * The one-sided difference tangent of RockLaw at a Mohr-Coulomb point
   * (tension damage @p damage on or off) against central differences, and
   * the mirrored strain's stress and tangent against the mirrored ones.
   */
  void
  check_difference_tangent(rockcut_tests::Log          &log,
                           const std::string           &tag,
                           const SymmetricTensor<2, 3> &strain,
                           const double                 confinement,
                           const bool                   damage)
  {
    material::MaterialParameters p;
    p.elasticity.youngs_modulus         = 50e9;
    p.elasticity.poisson_ratio          = 0.25;
    p.yield.surface                     = material::YieldSurface::mohr_coulomb;
    p.yield.friction_angle              = 30 * M_PI / 180;
    p.yield.dilation_angle              = 10 * M_PI / 180;
    p.hardening.table                   = {{0.0, 60e6}, {0.002, 100e6}};
    p.softening.enabled                 = true;
    p.softening.residual_strength       = 10e6;
    p.softening.residual_friction_angle = 25 * M_PI / 180;
    p.softening.softening_strain        = 0.05;
    p.softening.ductility_pressure      = 30e6;
    p.softening.dilatancy_decay_strain  = 0.02;
    p.damage.enabled                    = damage;
    p.damage.tensile_strength           = damage ? 5e6 : 0;
    p.damage.tensile_fracture_energy    = 10;
    const material::RockLaw            law = material::make_rock_law(p);
    const material::MaterialPointState virgin;
    const SymmetricTensor<2, 3>        initial =
      -confinement * unit_symmetric_tensor<3>();
    const double length   = 0.15e-3;
    const auto   evaluate = [&](const SymmetricTensor<2, 3> &e) {
      return law.evaluate(e, virgin, initial, 0, length);
    };
    const auto response = evaluate(strain);
    if (damage)
      log.check(tag + ": damage grows in the increment",
                response.state.damage.damage > 0,
                "(D = " + rockcut_tests::rounded(response.state.damage.damage) +
                  ")");
    else
      log.check(tag + ": the point yields",
                response.return_type != material::ReturnType::elastic,
                "(elastic)");
    // Where the damage grows the update has a kink (secant unloading), so
    // the tangent is checked on the loading side with a step ten times the
    // one RockLaw differentiates with; elsewhere by central differences.
    if (damage)
      log.check_below(tag + ": tangent vs loading-side differences",
                      tangent_error(evaluate, strain, 1e-8, true),
                      1e-3);
    else
      log.check_below(tag + ": tangent vs central differences",
                      tangent_error(evaluate, strain, 1e-10),
                      1e-4);
    const auto mirror = evaluate(mirrored(strain));
    log.check_below(tag + ": mirrored strain, mirrored stress",
                    (mirror.stress - mirrored(response.stress)).norm() /
                      response.stress.norm(),
                    1e-12);
    log.check_below(tag + ": mirrored strain, mirrored tangent",
                    (mirror.tangent - mirrored(response.tangent)).norm() /
                      response.tangent.norm(),
                    1e-9);
  }

  SymmetricTensor<2, 3>
  strain_state(const double volumetric, const double shear_scale)
  {
    SymmetricTensor<2, 3> e;
    e[0][0] = volumetric / 3 - 2 * shear_scale;
    e[1][1] = volumetric / 3 + 1.2 * shear_scale;
    e[2][2] = volumetric / 3 + 0.8 * shear_scale;
    e[0][1] = 0.7 * shear_scale;
    e[1][2] = -0.4 * shear_scale;
    e[0][2] = 0.3 * shear_scale;
    return e;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log               log;
  material::MaterialPointState     virgin;
  material::MaterialPointState     hardened;
  hardened.equivalent_plastic_strain = 0.004;
  material::MaterialPointState saturated;
  saturated.equivalent_plastic_strain = 0.02;

  for (const auto &flow :
       {std::make_pair(35.0, 35.0), std::make_pair(35.0, 10.0)})
    {
      const auto        law = make_law(flow.first, flow.second);
      const std::string tag = "phi " + rockcut_tests::rounded(flow.first) +
                              " psi " + rockcut_tests::rounded(flow.second);
      check_state(log,
                  tag + ", elastic",
                  law,
                  strain_state(-1e-4, 1e-4),
                  virgin,
                  material::ReturnType::elastic);
      check_state(log,
                  tag + ", cone, hardening",
                  law,
                  strain_state(-2e-3, 2e-3),
                  virgin,
                  material::ReturnType::cone);
      check_state(log,
                  tag + ", cone, hardened",
                  law,
                  strain_state(-1e-3, 2e-3),
                  hardened,
                  material::ReturnType::cone);
      check_state(log,
                  tag + ", cone, perfectly plastic",
                  law,
                  strain_state(-1e-3, 3e-3),
                  saturated,
                  material::ReturnType::cone);
      // Near the apex: bisect for the volumetric strain where the return
      // switches from the cone to the apex, then step just back onto the cone.
      const SymmetricTensor<2, 3> initial = -10e6 * unit_symmetric_tensor<3>();
      double                      on_cone = -2e-3, at_apex = 6e-3;
      for (unsigned int k = 0; k < 60; ++k)
        {
          const double middle = (on_cone + at_apex) / 2;
          if (law.evaluate(strain_state(middle, 2e-4), virgin, initial)
                .return_type == material::ReturnType::apex)
            at_apex = middle;
          else
            on_cone = middle;
        }
      check_state(log,
                  tag + ", cone near the apex",
                  law,
                  strain_state(on_cone - 1e-6, 2e-4),
                  virgin,
                  material::ReturnType::cone);
      check_state(log,
                  tag + ", apex next to the cone",
                  law,
                  strain_state(at_apex + 1e-6, 2e-4),
                  virgin,
                  material::ReturnType::apex);
      check_state(log,
                  tag + ", apex, hardening",
                  law,
                  strain_state(6e-3, 2e-4),
                  virgin,
                  material::ReturnType::apex);
    }
  check_difference_tangent(
    log, "Mohr-Coulomb point", strain_state(-2e-3, 2e-3), 20e6, false);
  // Tension along x past f_t, below the Mohr-Coulomb surface.
  SymmetricTensor<2, 3> tension;
  tension[0][0] = 2e-4;
  tension[0][1] = 2e-5;
  tension[1][2] = -1e-5;
  tension[0][2] = 1.5e-5;
  check_difference_tangent(log, "damaged point", tension, 0, true);
  return log.exit_code();
}
