#ifndef rockcut_discrepancy_discrepancy_report_h
#define rockcut_discrepancy_discrepancy_report_h

#include <rockcut/discrepancy/parametric_model.h>
#include <rockcut/discrepancy/workflow.h>

#include <string>

namespace rockcut
{
  namespace discrepancy
  {
    /** What the workflow cost. */
    struct RunCounts
    {
      /** Forward runs made (all ranks). */
      unsigned int runs = 0;
      /** Forward runs answered from the cache. */
      unsigned int cache_hits = 0;
      /** MPI ranks. */
      unsigned int ranks = 1;
      /** Wall time in s. */
      double seconds = 0;
    };

    /**
     * Write discrepancy_report.txt: the base fit, the per-round score
     * tables, the fitted effects with standard errors, the gap per block
     * before and after, the verdict and the run counts.
     */
    void
    write_report(const std::string     &directory,
                 const ParametricModel &model,
                 const WorkflowResult  &result,
                 const RunCounts       &counts);

    /**
     * Write discrepancy.json with named_effects, chi2_per_dof_before,
     * chi2_per_dof_after, verdict, the fitted values with their errors, the
     * blocks and the counts.
     */
    void
    write_json(const std::string     &directory,
               const ParametricModel &model,
               const WorkflowResult  &result,
               const RunCounts       &counts);

    /**
     * Write discrepancy_<test>.csv (x, data, sigma, base model, final model
     * per channel) and a gnuplot PNG per test. Returns "" or why gnuplot
     * did not run.
     */
    std::string
    write_plots(const std::string     &directory,
                const ParametricModel &model,
                const WorkflowResult  &result);
  } // namespace discrepancy
} // namespace rockcut

#endif
