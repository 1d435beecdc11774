// The quasi-static run: load stepping with cutbacks over the obstacle's
// path, for one or more refinement cycles, and the results.
#ifndef rockcut_solver_simulator_h
#define rockcut_solver_simulator_h

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <rockcut/parameters/run_parameters.h>
#include <rockcut/postprocess/results.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rockcut
{
  namespace solver
  {
    using namespace dealii;

    /**
     * Thrown when a load step cannot be solved even after the allowed
     * cutbacks. The message says where, shows the residual history and what
     * to try.
     */
    class NonConvergence : public std::runtime_error
    {
    public:
      using std::runtime_error::runtime_error;
    };

    /** A self-check computed from the solution, with its verdict. */
    struct Check
    {
      /** What is checked. */
      std::string name;
      /** The measured value. */
      double value = 0;
      /** The bound it must not exceed. */
      double bound = 0;
      /** Whether value <= bound. */
      bool passed = false;
    };

    /** What a run produced (also written to the output directory). */
    struct RunResult
    {
      /** The converged steps of the last cycle. */
      std::vector<postprocess::StepRecord> steps;
      /** One record per refinement cycle. */
      std::vector<postprocess::CycleRecord> cycles;
      /** Force means over the steady window of the last cycle. */
      postprocess::SteadyWindow window;
      /** Degrees of freedom of the last cycle. */
      types::global_dof_index n_dofs = 0;
      /** Smallest cell size of the last cycle, m. */
      double h_min = 0;
      /** Active cells of the last cycle. */
      types::global_cell_index n_cells = 0;
      /** Wall time of the whole run in s. */
      double wall_time = 0;
      /** Self-checks of the last cycle. */
      std::vector<Check> checks;
      /**
       * Further figures of the engine for summary.json, in order (e.g. the
       * explicit engine's energy balance): key and value.
       */
      std::vector<std::pair<std::string, double>> metrics;
    };

    /**
     * What a cutting run's engine holds besides its model: the parameters,
     * the communicator, whether files are written, the screen on rank 0,
     * the timer and the output directory.
     */
    struct RunFrame
    {
      /** Set up for @p parameters on @p comm. */
      RunFrame(const RunParameters &parameters,
               const MPI_Comm       comm,
               const bool           write_files);

      /** Prepare the output directory if files are written. */
      void
      prepare_directory();

      RunParameters      parameters;
      MPI_Comm           comm;
      bool               write_files;
      ConditionalOStream pcout;
      TimerOutput        timer;
      /** The output directory ("" while nothing is written). */
      std::string directory;
    };

    /**
     * Runs the load history of a parameter set in dimension dim: the
     * obstacle indents in 'Loading/Indentation steps' equal steps, then
     * cuts in 'Loading/Cut steps'. A step that Newton cannot solve is
     * halved up to 'Solver/Maximum cutbacks' times; then NonConvergence is
     * thrown (after summary.json records the failure).
     */
    template <int dim>
    class Simulator : private RunFrame
    {
    public:
      /**
       * Set up for @p parameters on @p comm. If @p write_files is false
       * nothing is written to disk (used by tests that compare runs).
       */
      Simulator(const RunParameters &parameters,
                const MPI_Comm       comm,
                const bool           write_files = true);

      /** Run all cycles and return the results. */
      RunResult
      run();

    private:
      /** Run the load history on the mesh of refinement cycle @p cycle. */
      void
      run_cycle(const unsigned int cycle, RunResult &result);

      /** Print the results and checks (rank 0). */
      void
      report(const RunResult &result);
    };

    /** Run @p parameters in their dimension. */
    RunResult
    run_simulation(const RunParameters &parameters,
                   const MPI_Comm       comm,
                   const bool           write_files = true);
  } // namespace solver
} // namespace rockcut

#endif
