// Screen reports, self-checks and summary.json of a run.
#ifndef rockcut_postprocess_run_report_h
#define rockcut_postprocess_run_report_h

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>

#include <rockcut/parameters/run_parameters.h>
#include <rockcut/postprocess/results.h>
#include <rockcut/solver/simulator.h>

#include <string>
#include <vector>

namespace rockcut
{
  namespace postprocess
  {
    using namespace dealii;

    /** What the run is, on rank 0. */
    void
    print_run_header(ConditionalOStream &out, const RunParameters &parameters);

    /** Mesh size of a cycle, on rank 0. */
    void
    print_cycle_header(ConditionalOStream            &out,
                       const RunParameters           &parameters,
                       const unsigned int             cycle,
                       const types::global_cell_index n_cells,
                       const types::global_dof_index  n_dofs,
                       const std::size_t              n_local_candidates,
                       const MPI_Comm                 comm);

    /**
     * The progress line of a converged step. In test mode the line holds
     * only results, rounded to four significant digits.
     */
    void
    print_step(ConditionalOStream  &out,
               const RunParameters &parameters,
               const StepRecord    &record);

    /** The steady-window results and the self-check verdicts. */
    void
    print_results(ConditionalOStream      &out,
                  const RunParameters     &parameters,
                  const solver::RunResult &result);

    /**
     * Checks that can fail, computed from the converged steps: the stress
     * is plastically admissible, no candidate node penetrates the obstacle,
     * the contact pressure is compressive at every active node, and (3D,
     * cutter centred on a block) the lateral force vanishes by symmetry.
     */
    std::vector<solver::Check>
    self_checks(const RunParameters     &parameters,
                const solver::RunResult &result);

    /**
     * Write summary.json into @p directory (rank 0). A non-empty
     * @p failure marks the run as failed with that message.
     */
    void
    write_summary(const std::string       &directory,
                  const RunParameters     &parameters,
                  const solver::RunResult &result,
                  const MPI_Comm           comm,
                  const std::string       &failure);

    /** A number rounded to four significant digits, for test output. */
    std::string
    rounded(const double value);

    /**
     * The frame of a cutting run that its engines share: print the run
     * header, call @p run_cycle(cycle, result) for each refinement cycle
     * (timing it), then record the wall time, put the self-checks before
     * the checks the engine added and, if @p directory is not empty, write
     * cycles.csv and summary.json. When run_cycle throws a
     * solver::NonConvergence (or a class derived from it), summary.json
     * records the failure and the exception is passed on.
     */
    template <typename RunCycle>
    solver::RunResult
    run_cycles(const RunParameters &parameters,
               const MPI_Comm       comm,
               ConditionalOStream  &out,
               const std::string   &directory,
               RunCycle           &&run_cycle)
    {
      Timer             wall(comm, true);
      solver::RunResult result;
      print_run_header(out, parameters);
      try
        {
          for (unsigned int cycle = 0; cycle < parameters.refinement.n_cycles;
               ++cycle)
            {
              Timer cycle_timer(comm, true);
              run_cycle(cycle, result);
              result.cycles.back().wall_time = cycle_timer.wall_time();
            }
        }
      catch (const solver::NonConvergence &failure)
        {
          result.wall_time = wall.wall_time();
          if (!directory.empty())
            write_summary(directory, parameters, result, comm, failure.what());
          throw;
        }
      result.wall_time  = wall.wall_time();
      const auto checks = self_checks(parameters, result);
      result.checks.insert(result.checks.begin(), checks.begin(), checks.end());
      if (!directory.empty())
        {
          write_cycles_file(directory + "cycles.csv", result.cycles);
          write_summary(directory, parameters, result, comm, "");
        }
      return result;
    }
  } // namespace postprocess
} // namespace rockcut

#endif
