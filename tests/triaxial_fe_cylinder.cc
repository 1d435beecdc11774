// The two triaxial methods agree on a homogeneous test. A 3D FE cylinder
// (80 hexahedra, two ranks, frictionless platens, pressure on the mantle)
// and the material-point driver run the same Drucker-Prager law with a
// hardening-softening table at 0 MPa and 3000 psi. Without damage the FE
// solution is homogeneous, so its volume averages of deviatoric stress,
// lateral and volumetric strain equal the material point's at every step,
// also on the softening branch. With damage the two agree until damage
// starts; after that each cell softens over its own length L_e, so the FE
// averages depart from the point (which uses one length) and the FE
// specimen still damages.
#include <rockcut/material/rock_material.h>
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/triaxial/fe_triaxial_test.h>
#include <rockcut/triaxial/triaxial_test.h>

#include <tuple>

#include "rockcut_tests.h"

using namespace rockcut;

namespace
{
  std::string
  parameters(const bool damage)
  {
    return std::string(R"(
set Simulation type = triaxial
subsection Material
  subsection Elasticity
    set Young's modulus = 30 GPa
    set Poisson's ratio = 0.25
  end
  subsection Yield
    set Friction angle = 35 deg
    set Dilation angle = 15 deg
  end
  subsection Hardening
    set Table = 0 : 60 MPa, 0.002 : 80 MPa, 0.003 : 90 MPa, 0.006 : 60 MPa
  end
  subsection Damage
    set Enable damage   = )") +
           (damage ? "true" : "false") + R"(
    set Fracture energy = 2000 J/m^2
  end
end
subsection Solver
  set Linear solver = direct
end
subsection Triaxial test
  set Method               = finite element
  set Confinements         = 0 MPa, 3000 psi
  set Maximum axial strain = 0.01
  set Axial strain steps   = 50
  set Specimen refinements = 1
end
)";
  }

  /** Largest |a - b| of a quantity along two curves of equal length. */
  template <typename Quantity>
  double
  largest_difference(const triaxial::TriaxialCurve &a,
                     const triaxial::TriaxialCurve &b,
                     const unsigned int             n,
                     const Quantity                &quantity)
  {
    double worst = 0;
    for (unsigned int k = 0; k < n; ++k)
      worst = std::max(worst,
                       std::abs(quantity(a.points[k]) - quantity(b.points[k])));
    return worst;
  }

  /**
   * Compare the FE and material-point curves over their first @p n states:
   * deviatoric stress relative to the peak, lateral and volumetric strain
   * relative to the largest axial strain.
   */
  void
  compare(rockcut_tests::Log            &log,
          const std::string             &what,
          const triaxial::TriaxialCurve &fe,
          const triaxial::TriaxialCurve &point,
          const unsigned int             n)
  {
    using Quantity         = double (*)(const material::TriaxialPoint &);
    const double q_scale   = point.peak_deviatoric_stress();
    const double eps_scale = point.points[n - 1].axial_strain;
    const std::vector<std::tuple<std::string, Quantity, double, double>>
      quantities = {
        {"deviatoric stress",
         [](const material::TriaxialPoint &p) { return p.deviatoric_stress; },
         q_scale,
         1e-6},
        {"axial strain",
         [](const material::TriaxialPoint &p) { return p.axial_strain; },
         eps_scale,
         1e-9},
        {"lateral strain",
         [](const material::TriaxialPoint &p) { return p.lateral_strain; },
         eps_scale,
         1e-6},
        {"volumetric strain",
         [](const material::TriaxialPoint &p) { return p.volumetric_strain; },
         eps_scale,
         1e-6}};
    for (const auto &[name, quantity, scale, tolerance] : quantities)
      log.check_below(what + ": " + name,
                      largest_difference(fe, point, n, quantity) / scale,
                      tolerance);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log                       log;
  for (const bool damage : {false, true})
    {
      const RunParameters p =
        read_run_parameters_from_string(parameters(damage));
      const auto law = material::make_rock_law(p.material);
      for (const double confinement : p.triaxial.confinements)
        {
          const auto fe =
            triaxial::run_fe_triaxial_test(p, law, confinement, MPI_COMM_WORLD);
          const auto point =
            triaxial::run_triaxial_test(law,
                                        confinement,
                                        p.triaxial.max_axial_strain,
                                        p.triaxial.n_steps,
                                        p.triaxial.characteristic_length);
          const std::string at =
            " at " + rockcut_tests::rounded(confinement / 1e6) + " MPa";
          log.check("FE curve has every step" + at,
                    fe.points.size() == point.points.size());
          if (!damage)
            {
              compare(log,
                      "no damage, whole curve" + at,
                      fe,
                      point,
                      fe.points.size());
              log.check("the table softens past the peak" + at,
                        point.points.back().deviatoric_stress <
                          0.95 * point.peak_deviatoric_stress());
              continue;
            }
          unsigned int undamaged = 0;
          while (undamaged < fe.points.size() &&
                 fe.points[undamaged].state.damage.damage == 0)
            ++undamaged;
          log.check("damage starts within the test" + at,
                    undamaged > 1 && undamaged < fe.points.size());
          compare(log, "damage, up to its start" + at, fe, point, undamaged);
          log.check("FE specimen damages" + at,
                    fe.points.back().state.damage.damage > 0.01);
          // The cells (L_e about 7 mm) soften faster than the 1 mm point.
          log.check(
            "after the start the cells' own L_e shows" + at,
            largest_difference(fe, point, fe.points.size(), [](const auto &p) {
              return p.deviatoric_stress;
            }) > 1e-3 * point.peak_deviatoric_stress());
        }
    }
  return log.exit_code();
}
