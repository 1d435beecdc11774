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

    /** Run a calibration; 2 if the fit did not converge. */
    int
    run_calibration(const RunParameters &parameters)
    {
      const auto fit =
        calibration::run_calibration_mode(parameters, MPI_COMM_WORLD);
      if (fit.converged)
        return 0;
      if (is_root())
        std::cerr << "rockcut: the calibration did not converge: " << fit.report
                  << std::endl;
      return 2;
    }

    /** Run the discrepancy workflow; 2 if one of its fits failed. */
    int
    run_discrepancy(const RunParameters &parameters)
    {
      const auto result =
        discrepancy::run_discrepancy_mode(parameters, MPI_COMM_WORLD);
      if (result.base_fit.converged && result.final_fit.converged)
        return 0;
      if (is_root())
        std::cerr << "rockcut: a least-squares fit of the discrepancy "
                     "workflow did not converge (see discrepancy_report.txt)"
                  << std::endl;
      return 2;
    }

    /** Run a parametric study; 2 if a case failed. */
    int
    run_study(const RunParameters &parameters)
    {
      unsigned int failed = 0;
      for (const auto &r :
           study::run_parametric_study(parameters, MPI_COMM_WORLD))
        failed += r.status != "ok";
      if (failed == 0)
        return 0;
      if (is_root())
        std::cerr << "rockcut: " << failed
                  << " case(s) of the parametric study did not converge or "
                     "failed a self-check (see study.csv)"
                  << std::endl;
      return 2;
    }

    /** Run a cut; 4 if a self-check failed. */
    int
    run_cutting(const RunParameters &parameters)
    {
      const solver::RunResult result =
        solver::run_simulation(parameters, MPI_COMM_WORLD);
      for (const solver::Check &check : result.checks)
        if (!check.passed)
          {
            if (is_root())
              std::cerr << "rockcut: self-check failed: " << check.name << " = "
                        << check.value << " exceeds " << check.bound
                        << std::endl;
            return 4;
          }
      return 0;
    }

    /** Run what 'Simulation type' selects and return the exit code. */
    int
    run_mode(const RunParameters &parameters)
    {
      switch (parameters.simulation_type)
        {
          case SimulationType::triaxial:
            triaxial::run_triaxial_mode(parameters, MPI_COMM_WORLD);
            return 0;
          case SimulationType::calibration:
            return run_calibration(parameters);
          case SimulationType::synthetic_data:
            discrepancy::run_synthetic_data_mode(parameters, MPI_COMM_WORLD);
            return 0;
          case SimulationType::discrepancy:
            return run_discrepancy(parameters);
          case SimulationType::parametric_study:
            return run_study(parameters);
          case SimulationType::cutting:
            break;
        }
      return run_cutting(parameters);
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
        return run_mode(read_run_parameters(first));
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
