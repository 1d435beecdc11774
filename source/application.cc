#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <rockcut/application.h>
#include <rockcut/calibration/calibration_run.h>
#include <rockcut/discrepancy/discrepancy_run.h>
#include <rockcut/parameters/input_error.h>
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/solver/simulator.h>
#include <rockcut/study/parametric_study.h>
#include <rockcut/triaxial/triaxial_run.h>

#include <iostream>
#include <string>

namespace rockcut
{
  namespace
  {
    const char *usage =
      "usage: rockcut FILE.prm | rockcut --validate FILE.prm | rockcut "
      "--print-parameters";

    bool
    is_root()
    {
      return dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;
    }

    void
    print_parameters()
    {
      dealii::ParameterHandler prm;
      RunParameters::declare(prm);
      if (is_root())
        prm.print_parameters(std::cout,
                             dealii::ParameterHandler::PRM |
                               dealii::ParameterHandler::KeepDeclarationOrder);
    }
  } // namespace

  int
  run_application(int argc, char **argv)
  {
    const std::string first = argc > 1 ? argv[1] : "";
    try
      {
        if (first == "--print-parameters" && argc == 2)
          {
            print_parameters();
            return 0;
          }
        if (first == "--validate" && argc == 3)
          {
            read_run_parameters(argv[2]);
            if (is_root())
              std::cout << argv[2] << ": valid" << std::endl;
            return 0;
          }
        if (argc != 2 || first.empty() || first[0] == '-')
          throw InputError(std::string("command line: ") + usage);
        const RunParameters parameters = read_run_parameters(first);
        if (parameters.simulation_type == SimulationType::triaxial)
          {
            triaxial::run_triaxial_mode(parameters, MPI_COMM_WORLD);
            return 0;
          }
        if (parameters.simulation_type == SimulationType::calibration)
          {
            const auto fit =
              calibration::run_calibration_mode(parameters, MPI_COMM_WORLD);
            if (fit.converged)
              return 0;
            if (is_root())
              std::cerr << "rockcut: the calibration did not converge: "
                        << fit.report << std::endl;
            return 2;
          }
        if (parameters.simulation_type == SimulationType::synthetic_data)
          {
            discrepancy::run_synthetic_data_mode(parameters, MPI_COMM_WORLD);
            return 0;
          }
        if (parameters.simulation_type == SimulationType::discrepancy)
          {
            const auto result =
              discrepancy::run_discrepancy_mode(parameters, MPI_COMM_WORLD);
            if (result.base_fit.converged && result.final_fit.converged)
              return 0;
            if (is_root())
              std::cerr << "rockcut: a least-squares fit of the discrepancy "
                           "workflow did not converge (see "
                           "discrepancy_report.txt)"
                        << std::endl;
            return 2;
          }
        if (parameters.simulation_type == SimulationType::parametric_study)
          {
            unsigned int failed = 0;
            for (const auto &r :
                 study::run_parametric_study(parameters, MPI_COMM_WORLD))
              failed += r.status != "ok";
            if (failed == 0)
              return 0;
            if (is_root())
              std::cerr << "rockcut: " << failed
                        << " case(s) of the parametric study did not converge "
                           "or failed a self-check (see study.csv)"
                        << std::endl;
            return 2;
          }
        const solver::RunResult result =
          solver::run_simulation(parameters, MPI_COMM_WORLD);
        for (const solver::Check &check : result.checks)
          if (!check.passed)
            {
              if (is_root())
                std::cerr << "rockcut: self-check failed: " << check.name
                          << " = " << check.value << " exceeds " << check.bound
                          << std::endl;
              return 4;
            }
        return 0;
      }
    catch (const InputError &error)
      {
        if (is_root())
          std::cerr << "rockcut: input error: " << error.what() << std::endl;
        return 1;
      }
    catch (const solver::NonConvergence &error)
      {
        if (is_root())
          std::cerr << "rockcut: " << error.what() << std::endl;
        return 2;
      }
    catch (const std::runtime_error &error)
      {
        // E.g. a material point that cannot follow its triaxial path.
        if (is_root())
          std::cerr << "rockcut: " << error.what() << std::endl;
        return 2;
      }
  }
} // namespace rockcut
