#ifndef rockcut_discrepancy_discrepancy_run_h
#define rockcut_discrepancy_discrepancy_run_h

#include <deal.II/base/mpi.h>

#include <rockcut/discrepancy/workflow.h>
#include <rockcut/parameters/run_parameters.h>

namespace rockcut
{
  namespace discrepancy
  {
    /**
     * 'Simulation type = discrepancy': read the tests and observations,
     * build the rock model of subsection 'Material' with the base
     * parameters and candidate effects of subsection 'Discrepancy', run the
     * workflow (forward runs spread over the ranks of @p comm) and write
     * discrepancy_report.txt, discrepancy.json and one PNG per test into
     * the output directory. Returns the result (on every rank).
     */
    WorkflowResult
    run_discrepancy_mode(const RunParameters &parameters, const MPI_Comm comm);

    /**
     * 'Simulation type = synthetic data': simulate the tests of subsection
     * 'Synthetic data' with the rock law of subsection 'Material' plus the
     * hidden effects, on the finer strain grid, add Gaussian noise of the
     * stated sigma from the seed, and write tests.csv and observations.csv
     * (blocks pre-peak, peak, post-peak from the true curve) into the
     * output directory.
     */
    void
    run_synthetic_data_mode(const RunParameters &parameters,
                            const MPI_Comm       comm);
  } // namespace discrepancy
} // namespace rockcut

#endif
