#ifndef rockcut_discrepancy_score_test_h
#define rockcut_discrepancy_score_test_h

#include <string>
#include <vector>

namespace rockcut
{
  namespace discrepancy
  {
    /**
     * A dense matrix stored by columns: column j is the weighted sensitivity
     * of every observation to parameter j. "Weighted" means multiplied by
     * 1/sigma, so that W = I in every formula below.
     */
    using Columns = std::vector<std::vector<double>>;

    /** The outcome of the score test of one candidate effect. */
    struct ScoreResult
    {
      /** z = J~^T r / |J~|, r the weighted residual (data - model). */
      double z = 0;
      /** One-sided p-value 1 - Phi(z). */
      double p_value = 1;
      /** |J_k| (weighted), the effect's raw sensitivity. */
      double sensitivity = 0;
      /** |J~_k| / |J_k|: the part the base parameters cannot mimic. */
      double unaliased_fraction = 0;
      /**
       * Coefficients b of the projection J_k ~ J_theta b: which base
       * parameters explain the effect (scaled by their columns' norms).
       */
      std::vector<double> alias_weights;
    };

    /**
     * The score (Lagrange-multiplier) test of one candidate with weighted
     * sensitivity @p candidate, given the weighted residual @p residual of
     * the base fit and the weighted Jacobian @p base of its parameters:
     *   J~ = J_k - J_theta (J_theta^T J_theta)^+ J_theta^T J_k,
     *   z  = J~^T r / sqrt(J~^T J~).
     * The pseudo-inverse (SVD, relative cut 1e-12) copes with base
     * parameters the data do not determine.
     */
    ScoreResult
    score_test(const std::vector<double> &residual,
               const Columns             &base,
               const std::vector<double> &candidate);

    /** The projection of @p v off the span of @p columns (least squares). */
    std::vector<double>
    project_out(const Columns &columns, const std::vector<double> &v);

    /**
     * Least-squares coefficients b of v ~ columns b (SVD pseudo-inverse).
     */
    std::vector<double>
    least_squares_coefficients(const Columns             &columns,
                               const std::vector<double> &v);

    /** Standard normal cumulative distribution. */
    double
    normal_cdf(const double x);

    /** Standard normal quantile (inverse of normal_cdf), 0 < p < 1. */
    double
    normal_quantile(const double p);

    /**
     * Upper quantile of chi-squared with @p dof degrees of freedom:
     * the x with P(X > x) = @p alpha (Wilson-Hilferty for dof > 1, exact
     * for dof = 1).
     */
    double
    chi2_upper_quantile(const double alpha, const unsigned int dof);

    /**
     * Holm's step-down correction of @p p_values at family level @p alpha:
     * the indices judged significant, most significant first.
     */
    std::vector<unsigned int>
    holm_significant(const std::vector<double> &p_values, const double alpha);

    /** Sum of squares. */
    double
    sum_of_squares(const std::vector<double> &v);
  } // namespace discrepancy
} // namespace rockcut

#endif
