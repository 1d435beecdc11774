// The two triaxial methods agree on a homogeneous test. A 3D FE cylinder
// (80 hexahedra, two ranks, frictionless platens, pressure on the mantle)
// and the material-point driver run the same law at 0 MPa and 3000 psi: a
// Drucker-Prager cone with a hardening-softening table, and the
// Mohr-Coulomb surface with its softening of strength, friction and
// dilatancy. Both soften locally at the point, so the FE solution stays
// homogeneous and its volume averages of deviatoric stress, lateral and
// volumetric strain equal the material point's at every step, also on the
// softening branch (Mohr-Coulomb at 0 MPa: to the peak, and within 5 %
// past it, where the compression edge's flow split is not unique).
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
  parameters(const bool mohr_coulomb)
  {
    // Drucker-Prager with a table that softens past its peak, or
    // Mohr-Coulomb with the table up to the peak and the softening of
    // subsection Softening (strength and friction), both local to the
    // point: a homogeneous specimen stays homogeneous.
    const std::string yield =
      mohr_coulomb ?
        "    set Surface = mohr coulomb\n" :
        "    set Surface = drucker prager\n    set Cone match = outer\n";
    const std::string table =
      mohr_coulomb ?
        "0 : 60 MPa, 0.002 : 80 MPa, 0.003 : 90 MPa" :
        "0 : 60 MPa, 0.002 : 80 MPa, 0.003 : 90 MPa, 0.006 : 60 MPa";
    const std::string softening =
      mohr_coulomb ? "  subsection Softening\n    set Enable softening = true\n"
                     "    set Residual friction angle = 30 deg\n"
                     "    set Softening strain = 0.01\n"
                     "    set Dilatancy decay strain = 0.005\n  end\n" :
                     "";
    return std::string(R"(
set Simulation type = triaxial
subsection Material
  subsection Elasticity
    set Young's modulus = 30 GPa
    set Poisson's ratio = 0.25
  end
  subsection Yield
)") + yield +
           R"(    set Friction angle = 35 deg
    set Dilation angle = 15 deg
  end
  subsection Hardening
    set Table = )" +
           table + R"(
  end
)" + softening +
           R"(end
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
          const unsigned int             n,
          const double                   relax = 1)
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
                      relax * tolerance);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log                       log;
  for (const bool mohr_coulomb : {false, true})
    {
      const RunParameters p =
        read_run_parameters_from_string(parameters(mohr_coulomb));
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
            std::string(mohr_coulomb ? "Mohr-Coulomb softening" :
                                       "Drucker-Prager table softening") +
            " at " + rockcut_tests::rounded(confinement / 1e6) + " MPa";
          log.check(at + ": FE curve has every step",
                    fe.points.size() == point.points.size());
          if (mohr_coulomb && confinement == 0)
            {
              // Uniaxially the point sits on the compression edge
              // (sigma_2 = sigma_3), where the split of the flow between
              // the two planes is not unique: the FE cylinder's round-off
              // picks a slightly different split once it softens. Up to the
              // peak the curves agree to round-off; past it within 5 %.
              unsigned int peak = 0;
              for (unsigned int k = 0; k < point.points.size(); ++k)
                if (point.points[k].deviatoric_stress >
                    point.points[peak].deviatoric_stress)
                  peak = k;
              compare(log, at + ", to the peak", fe, point, peak + 1);
              compare(log,
                      at + ", whole curve (5 %)",
                      fe,
                      point,
                      fe.points.size(),
                      5e4);
            }
          else
            compare(log, at + ", whole curve", fe, point, fe.points.size());
          log.check(at + ": the strength softens past the peak",
                    point.points.back().deviatoric_stress <
                      0.95 * point.peak_deviatoric_stress());
        }
    }
  return log.exit_code();
}
