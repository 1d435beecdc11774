#include <rockcut/postprocess/output_directory.h>
#include <rockcut/postprocess/triaxial_figure.h>
#include <rockcut/triaxial/fe_triaxial_test.h>
#include <rockcut/triaxial/triaxial_run.h>
#include <rockcut/triaxial/triaxial_test.h>

#include <algorithm>
#include <iomanip>
#include <iostream>

namespace rockcut
{
  namespace triaxial
  {
    namespace
    {
      /**
       * Verdicts for the test suite: with a positive friction angle the
       * peak grows with confinement; the damage stays within [0, D_max].
       */
      void
      print_checks(const RunParameters              &parameters,
                   const std::vector<TriaxialCurve> &curves)
      {
        bool   increasing = true;
        double max_damage = 0;
        for (unsigned int i = 0; i < curves.size(); ++i)
          {
            if (i > 0 && curves[i].confinement > curves[i - 1].confinement)
              increasing =
                increasing && curves[i].peak_deviatoric_stress() >
                                curves[i - 1].peak_deviatoric_stress();
            for (const auto &p : curves[i].points)
              max_damage = std::max(max_damage, p.state.damage.damage);
          }
        const double cap = parameters.material.damage.enabled ?
                             parameters.material.damage.max_damage :
                             0.0;
        std::cout << "check peak grows with confinement: "
                  << (increasing ||
                          parameters.material.yield.friction_angle <= 0 ?
                        "OK" :
                        "FAIL")
                  << "\n"
                  << "check damage within [0, D_max]: "
                  << (max_damage <= cap + 1e-12 ? "OK" : "FAIL") << "\n";
      }
    } // namespace

    void
    run_triaxial_mode(const RunParameters &parameters, const MPI_Comm comm)
    {
      const bool root = Utilities::MPI::this_mpi_process(comm) == 0;
      const auto law  = material::make_rock_law(parameters.material);
      const bool finite_element =
        parameters.triaxial.method == TriaxialMethod::finite_element;
      std::vector<TriaxialCurve> curves;
      if (finite_element)
        for (const double confinement : parameters.triaxial.confinements)
          curves.push_back(
            run_fe_triaxial_test(parameters, law, confinement, comm));
      else
        curves = run_triaxial_tests(law, parameters.triaxial);
      const std::string directory =
        postprocess::prepare_output_directory(parameters.output,
                                              parameters.parameter_file,
                                              comm);
      if (!root)
        return;
      write_triaxial_csv(directory + "triaxial.csv", curves);
      std::cout << "triaxial tests of " << parameters.material.name;
      if (finite_element)
        std::cout << " on an FE cylinder of "
                  << parameters.triaxial.specimen_diameter * 1e3 << " mm x "
                  << parameters.triaxial.specimen_length * 1e3 << " mm ("
                  << parameters.triaxial.specimen_refinements
                  << " refinements), volume averages:\n";
      else
        std::cout << " at a material point (characteristic length "
                  << parameters.triaxial.characteristic_length * 1e3
                  << " mm):\n";
      for (const auto &curve : curves)
        {
          double peak_strain = 0, peak = 0;
          for (const auto &p : curve.points)
            if (p.deviatoric_stress > peak)
              {
                peak        = p.deviatoric_stress;
                peak_strain = p.axial_strain;
              }
          std::cout << "  confinement " << std::setw(8) << std::setprecision(4)
                    << curve.confinement / 1e6
                    << " MPa: peak deviatoric stress " << std::setw(8)
                    << std::setprecision(5) << peak / 1e6
                    << " MPa at axial strain " << std::setprecision(3)
                    << peak_strain << ", final damage " << std::setprecision(3)
                    << curve.points.back().state.damage.damage << "\n";
        }
      if (parameters.output.test_output)
        print_checks(parameters, curves);
      const std::string figure = postprocess::write_triaxial_figure(
        directory,
        "triaxial",
        "triaxial.csv",
        "",
        parameters.triaxial.confinements,
        parameters.material.name + (finite_element ?
                                      ", FE cylinder triaxial tests" :
                                      ", material-point triaxial tests"));
      if (!figure.empty() && !parameters.output.test_output)
        std::cout << "triaxial.png not made: " << figure << "\n";
      std::cout << "results in " << directory << std::endl;
    }
  } // namespace triaxial
} // namespace rockcut
