// Convergence of a parametric study in the mass scaling: the change of each
// geometry's means from one mass-scaling multiple to the next, smaller one.
#ifndef rockcut_study_mass_scaling_convergence_h
#define rockcut_study_mass_scaling_convergence_h

#include <rockcut/study/objectivity.h>
#include <rockcut/study/parametric_study.h>

#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace rockcut
{
  namespace study
  {
    /**
     * One geometry at two successive mass-scaling multiples of a study: the
     * heavier cut (the larger multiple, the more added density) and the
     * lighter one, nearer the physical inertia.
     */
    struct MassScalingComparison : CaseChanges
    {
      /**
       * The case at the larger and at the smaller multiple (the changes go
       * from the heavier to the lighter cut).
       */
      CaseResult heavier, lighter;
      /**
       * "converged" when |change| + 2 error of the MSE is below the
       * tolerance, "not converged" when |change| - 2 error is above it,
       * "undecided" otherwise.
       */
      std::string verdict;
    };

    /**
     * The successive-multiple pairs of @p results: cases with the same
     * chamfer, back-rake, confining pressure and groove level whose
     * multiples decrease from one to the next, both converged with their
     * self-checks.
     */
    std::vector<MassScalingComparison>
    compare_mass_scaling(const std::vector<CaseResult> &results,
                         const double                   tolerance);

    /**
     * Write the comparisons to a CSV file (changes in percent, the damping
     * shares as fractions of the cutter work).
     */
    void
    write_mass_scaling_csv(
      const std::string                        &filename,
      const std::vector<MassScalingComparison> &comparisons);

    /**
     * Print the comparisons as a table, changes in percent; with
     * @p test_output without the verdicts (a test's reference holds the
     * numbers, and the test asserts its own checks).
     */
    void
    print_mass_scaling(std::ostream                             &out,
                       const std::vector<MassScalingComparison> &comparisons,
                       const double                              tolerance,
                       const bool                                test_output);
  } // namespace study
} // namespace rockcut

#endif
