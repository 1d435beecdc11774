// The engines that advance a cutting run, found by 'Solver/Time
// integration': the quasi-static Simulator is built in; other engines (the
// explicit dynamics of include/rockcut/explicit/) register themselves, so
// that solver/ does not depend on them.
#ifndef rockcut_solver_engine_registry_h
#define rockcut_solver_engine_registry_h

#include <deal.II/base/mpi.h>

#include <rockcut/parameters/run_parameters.h>
#include <rockcut/solver/simulator.h>

#include <functional>

namespace rockcut
{
  namespace solver
  {
    /**
     * A cutting-run engine: runs @p parameters on the communicator and
     * returns what solver::run_simulation() returns (writing files only if
     * asked). It throws NonConvergence (or a class derived from it) when
     * the run cannot be completed.
     */
    using CuttingEngine = std::function<
      RunResult(const RunParameters &, const MPI_Comm, const bool)>;

    /**
     * Register @p engine for @p integration; returns true (for use in a
     * static initialiser of the engine's own source file).
     */
    bool
    register_cutting_engine(const TimeIntegration integration,
                            CuttingEngine         engine);

    /**
     * Run @p parameters with the engine registered for their 'Solver/Time
     * integration'; an InputError names the entry if none is registered.
     */
    RunResult
    run_registered_engine(const RunParameters &parameters,
                          const MPI_Comm       comm,
                          const bool           write_files);
  } // namespace solver
} // namespace rockcut

#endif
