#include <rockcut/parameters/input_error.h>
#include <rockcut/solver/engine_registry.h>

#include <map>

namespace rockcut
{
  namespace solver
  {
    namespace
    {
      /** The registered engines (a function-local static: no order issue). */
      std::map<TimeIntegration, CuttingEngine> &
      engines()
      {
        static std::map<TimeIntegration, CuttingEngine> registry;
        return registry;
      }
    } // namespace

    bool
    register_cutting_engine(const TimeIntegration integration,
                            CuttingEngine         engine)
    {
      engines()[integration] = std::move(engine);
      return true;
    }

    RunResult
    run_registered_engine(const RunParameters &parameters,
                          const MPI_Comm       comm,
                          const bool           write_files)
    {
      const auto found = engines().find(parameters.solver.time_integration);
      require(found != engines().end(),
              "Solver/Time integration",
              "no engine is registered for this time integration; use "
              "'quasi-static'");
      return found->second(parameters, comm, write_files);
    }
  } // namespace solver
} // namespace rockcut
