// Mesh objectivity of a parametric study: the change of each geometry's
// means from one groove refinement level to the next.
#ifndef rockcut_study_objectivity_h
#define rockcut_study_objectivity_h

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
     * A change b/a - 1 of a mean from a to b, and its standard error from
     * the standard errors of the two (independent) means, to first order:
     * (b/a) sqrt((e_a/a)^2 + (e_b/b)^2). NaN where a is 0 or not finite.
     */
    std::pair<double, double>
    relative_change(const double a,
                    const double error_a,
                    const double b,
                    const double error_b);

    /** The changes from one case to another, with standard errors. */
    struct CaseChanges
    {
      /** Changes (fractions) of the MSE, nominal MSE, Fc and Fn. */
      std::pair<double, double> mse, mse_nominal, cutting_force, normal_force;
    };

    /**
     * The changes from @p a to @p b (relative_change() of each mean with
     * its standard error; the nominal MSE carries no error).
     */
    CaseChanges
    case_changes(const CaseResult &a, const CaseResult &b);

    /**
     * A change @p v as a percentage for a table, "-30.0 +-  1.4 %", without
     * the error unless @p errors.
     */
    std::string
    format_change(const std::pair<double, double> &v, const bool errors);

    /**
     * The table columns of @p c: the MSE change, the nominal MSE change and
     * the Fc and Fn changes, in percent (format_change()).
     */
    std::string
    format_changes(const CaseChanges &c, const bool errors);

    /**
     * The CSV columns of @p c, each after a comma: the MSE change and its
     * error, the nominal MSE change, the Fc and Fn changes and their
     * errors, in percent.
     */
    void
    write_changes(std::ostream &out, const CaseChanges &c);

    /**
     * Whether two cases have the same chamfer, back-rake and confining
     * pressure (a study compares a geometry only with itself).
     */
    bool
    same_geometry_and_pressure(const StudyCase &a, const StudyCase &b);

    /**
     * "objective" when |change| + 2 error < tolerance, "not objective" when
     * |change| - 2 error > tolerance, "undecided" otherwise (also where the
     * change is not finite). All three are fractions.
     */
    std::string
    objectivity_verdict(const double change,
                        const double error,
                        const double tolerance);

    /** One geometry at two successive groove levels of a study. */
    struct LevelComparison : CaseChanges
    {
      /** The coarser and the finer case (the changes go from one to the other).
       */
      CaseResult coarse, fine;
      /** objectivity_verdict() of the MSE change. */
      std::string verdict;
    };

    /**
     * The successive-level pairs of @p results: cases with the same chamfer,
     * back-rake and confining pressure, one level apart in the study's list,
     * both converged with their self-checks. The nominal MSE carries no error
     * (the study does not keep one), so its change has none either.
     */
    std::vector<LevelComparison>
    compare_levels(const std::vector<CaseResult> &results,
                   const double                   tolerance);

    /** Write the comparisons to a CSV file (changes in percent). */
    void
    write_objectivity_csv(const std::string                  &filename,
                          const std::vector<LevelComparison> &comparisons);

    /**
     * Print the comparisons as a table, changes in percent; with
     * @p test_output without the verdicts (a test's reference holds the
     * numbers, and the test asserts its own checks).
     */
    void
    print_objectivity(std::ostream                       &out,
                      const std::vector<LevelComparison> &comparisons,
                      const double                        tolerance,
                      const bool                          test_output);
  } // namespace study
} // namespace rockcut

#endif
