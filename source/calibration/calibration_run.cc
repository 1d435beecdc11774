#include <rockcut/calibration/calibration_run.h>
#include <rockcut/parameters/parameter_file.h>
#include <rockcut/postprocess/output_directory.h>
#include <rockcut/postprocess/triaxial_figure.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace rockcut
{
  namespace calibration
  {
    namespace
    {
      std::string
      number(const double value, const int digits = 10)
      {
        std::ostringstream s;
        s << std::setprecision(digits) << value;
        return s.str();
      }

      std::string
      table_string(const std::vector<std::pair<double, double>> &table)
      {
        std::string s;
        for (const auto &point : table)
          s += (s.empty() ? "" : ", ") + number(point.first) + " : " +
               number(point.second) + " Pa";
        return s;
      }

      /** The lines of subsection Material in printed parameters. */
      std::string
      material_block(const std::string &printed)
      {
        std::istringstream in(printed);
        std::ostringstream out;
        std::string        line;
        int                depth  = 0;
        bool               inside = false;
        while (std::getline(in, line))
          {
            const auto  first = line.find_first_not_of(' ');
            std::string word =
              first == std::string::npos ? "" : line.substr(first);
            if (!inside && depth == 0 && word == "subsection Material")
              inside = true;
            if (word.rfind("subsection ", 0) == 0)
              ++depth;
            if (inside && !word.empty())
              out << line << '\n';
            if (word == "end" && --depth == 0 && inside)
              break;
          }
        return out.str();
      }

      /** The cohesion c of the Mohr-Coulomb envelope at initial yield. */
      double
      initial_cohesion(const material::MaterialParameters &m)
      {
        const double s   = m.hardening.table.front().second;
        const double phi = m.yield.friction_angle;
        return m.yield.strength_input == material::StrengthInput::cohesion ?
                 s :
                 s * (1 - std::sin(phi)) / (2 * std::cos(phi));
      }
    } // namespace

    void
    write_calibrated_material(const std::string &filename,
                              const std::string &parameter_file,
                              const material::MaterialParameters &material,
                              const MaterialFit                  &fit,
                              const std::string                  &header)
    {
      ParameterHandler prm;
      RunParameters::declare(prm);
      parse_parameter_file(prm, parameter_file);
      prm.enter_subsection("Material");
      prm.enter_subsection("Hardening");
      prm.set("Table", table_string(material.hardening.table));
      prm.leave_subsection();
      prm.enter_subsection("Yield");
      prm.set("Friction angle",
              number(material.yield.friction_angle * 180 / M_PI) + " deg");
      prm.set("Dilation angle",
              number(material.yield.dilation_angle * 180 / M_PI) + " deg");
      prm.leave_subsection();
      prm.enter_subsection("Softening");
      for (const auto &p : fit.parameters())
        if (p.field == FitField::softening_strain)
          prm.set("Softening strain",
                  number(material.softening.softening_strain));
        else if (p.field == FitField::ductility_pressure)
          prm.set("Ductility pressure",
                  number(material.softening.ductility_pressure * 1e-6) +
                    " MPa");
      prm.leave_subsection();
      prm.leave_subsection();
      std::ostringstream printed;
      prm.print_parameters(printed,
                           ParameterHandler::PRM | ParameterHandler::Short |
                             ParameterHandler::KeepDeclarationOrder);
      std::ofstream      out(filename);
      std::istringstream lines(header);
      std::string        line;
      while (std::getline(lines, line))
        out << "# " << line << '\n';
      out << material_block(printed.str());
    }

    namespace
    {
      /** The human-readable report of a fit. */
      std::string
      report_text(const RunParameters                        &parameters,
                  const MaterialFit                          &fit,
                  const TriaxialMisfit                       &misfit,
                  const FitResult                            &result,
                  const std::vector<triaxial::TriaxialCurve> &curves)
      {
        // Test output: no paths, iteration counts or long numbers.
        const bool         test   = parameters.output.test_output;
        const int          digits = test ? 3 : 6;
        std::ostringstream s;
        s << "calibration of " << parameters.material.name << "\n"
          << misfit.data().size() << " tests, " << result.n_residuals
          << " residuals, " << result.n_parameters << " parameters\n";
        if (!test)
          s << "data: " << parameters.calibration.data_file << "\n"
            << "solver: " << result.report << "\n";
        s << "chi2 " << number(result.chi2_start, digits) << " -> "
          << number(result.chi2, digits) << ", chi2/dof "
          << number(result.chi2_per_dof(), digits) << "\n"
          << "parameter                start          fitted   standard "
             "error  unit\n";
        const auto &p = fit.parameters();
        for (unsigned int i = 0; i < p.size(); ++i)
          s << std::left << std::setw(20) << p[i].name << std::right
            << std::setw(12) << number(p[i].start * p[i].unit_factor, 5)
            << std::setw(16)
            << number(result.values[i] * p[i].unit_factor, digits)
            << std::setw(16)
            << (result.standard_errors.empty() ?
                  std::string("singular") :
                  number(result.standard_errors[i] * p[i].unit_factor, 3))
            << "  " << p[i].unit << "\n";
        const auto fitted = fit.apply(result.values);
        s << "initial Mohr-Coulomb cohesion of the fitted material: "
          << number(initial_cohesion(fitted) / 1e6, digits) << " MPa\n";
        for (unsigned int t = 0; t < curves.size(); ++t)
          {
            double sum = 0;
            for (const auto &point : misfit.data()[t].points)
              sum += std::pow(
                triaxial::interpolate(curves[t], point.axial_strain).first -
                  point.deviatoric_stress,
                2);
            s << "  confinement " << number(curves[t].confinement / 1e6, 4)
              << " MPa: rms deviatoric stress misfit "
              << number(std::sqrt(sum / misfit.data()[t].points.size()) / 1e6,
                        3)
              << " MPa\n";
          }
        return s.str();
      }

      void
      write_json(const std::string &filename,
                 const MaterialFit &fit,
                 const FitResult   &result)
      {
        std::ofstream out(filename);
        out << std::setprecision(12) << "{\n  \"converged\": \""
            << (result.converged ? "yes" : "no") << "\",\n"
            << "  \"n_residuals\": " << result.n_residuals << ",\n"
            << "  \"n_parameters\": " << result.n_parameters << ",\n"
            << "  \"chi2_start\": " << result.chi2_start << ",\n"
            << "  \"chi2\": " << result.chi2 << ",\n"
            << "  \"chi2_per_dof\": " << result.chi2_per_dof() << ",\n"
            << "  \"parameters\": [";
        const auto &p = fit.parameters();
        for (unsigned int i = 0; i < p.size(); ++i)
          out << (i ? "," : "") << "\n    {\"name\": \"" << p[i].name
              << "\", \"unit\": \"" << p[i].unit
              << "\", \"start\": " << p[i].start * p[i].unit_factor
              << ", \"value\": " << result.values[i] * p[i].unit_factor
              << ", \"standard_error\": "
              << (result.standard_errors.empty() ?
                    std::string("null") :
                    number(result.standard_errors[i] * p[i].unit_factor, 12))
              << "}";
        out << "\n  ]\n}\n";
      }

      void
      write_data_csv(const std::string                   &filename,
                     const std::vector<TriaxialTestData> &tests)
      {
        std::ofstream out(filename);
        out << "confinement_Pa,axial_strain,deviatoric_stress_Pa,"
               "volumetric_strain\n"
            << std::setprecision(9);
        for (const auto &test : tests)
          for (const auto &p : test.points)
            out << test.confinement << ',' << p.axial_strain << ','
                << p.deviatoric_stress << ','
                << (p.has_volumetric ? number(p.volumetric_strain, 9) : "")
                << '\n';
      }
    } // namespace

    FitResult
    run_calibration_mode(const RunParameters &parameters, const MPI_Comm comm)
    {
      const auto &c = parameters.calibration;
      const auto  data =
        read_triaxial_data(c.data_file, "Calibration/Data file");
      const MaterialFit    fit(parameters.material, c.fitted_parameters);
      const TriaxialMisfit misfit(fit,
                                  data,
                                  parameters.triaxial,
                                  c.fit_volumetric_strain);
      const std::string    directory =
        postprocess::prepare_output_directory(parameters.output,
                                              parameters.parameter_file,
                                              comm);
      const FitResult result =
        fit_parameters(misfit, fit, fit.start_values(), c.max_iterations);
      if (Utilities::MPI::this_mpi_process(comm) != 0)
        return result;

      const auto        curves = misfit.curves(result.values);
      const std::string report =
        report_text(parameters, fit, misfit, result, curves);
      std::cout << report;
      if (parameters.output.test_output)
        std::cout << "check calibration converged: "
                  << (result.converged ? "OK" : "FAIL") << "\n"
                  << "check chi2 reduced: "
                  << (result.chi2 < result.chi2_start ? "OK" : "FAIL") << "\n";
      std::ofstream(directory + "calibration_report.txt") << report;
      write_json(directory + "calibration.json", fit, result);
      write_calibrated_material(directory + c.calibrated_material_file,
                                parameters.parameter_file,
                                fit.apply(result.values),
                                fit,
                                "Calibrated by rockcut against " + c.data_file +
                                  "\n" + report);
      std::vector<double> confinements;
      for (const auto &test : data)
        confinements.push_back(test.confinement);
      triaxial::write_triaxial_csv(directory + "triaxial.csv", curves);
      write_data_csv(directory + "calibration_data.csv", data);
      const std::string figure =
        postprocess::write_triaxial_figure(directory,
                                           "figure_2",
                                           "triaxial.csv",
                                           "calibration_data.csv",
                                           confinements,
                                           parameters.material.name +
                                             ": calibrated model against data");
      if (!figure.empty() && !parameters.output.test_output)
        std::cout << "figure_2.png not made: " << figure << "\n";
      std::cout << "results in " << directory << std::endl;
      return result;
    }
  } // namespace calibration
} // namespace rockcut
