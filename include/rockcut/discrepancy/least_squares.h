#ifndef rockcut_discrepancy_least_squares_h
#define rockcut_discrepancy_least_squares_h

#include <rockcut/discrepancy/parametric_model.h>
#include <rockcut/discrepancy/score_test.h>

#include <vector>

namespace rockcut
{
  namespace discrepancy
  {
    /** A weighted least-squares fit of some of a model's parameters. */
    struct FitResult
    {
      /** The full parameter vector at the solution (SI). */
      std::vector<double> values;
      /** Indices of the fitted parameters. */
      std::vector<unsigned int> fitted;
      /** Standard errors of the fitted parameters (SI), from (J^T J)^-1. */
      std::vector<double> errors;
      /** Weighted residual (data - model)/sigma at the solution. */
      std::vector<double> residual;
      /** Weighted sensitivities d(model/sigma)/dp of the fitted ones. */
      Columns jacobian;
      /** chi^2 = |residual|^2. */
      double chi2 = 0;
      /** Whether Ceres reported convergence. */
      bool converged = false;
      /** Levenberg-Marquardt iterations. */
      unsigned int iterations = 0;

      /** chi^2 over (observations - fitted parameters). */
      double
      chi2_per_dof() const;
    };

    /** The weighted residual (data - model)/sigma of @p prediction. */
    std::vector<double>
    weighted_residual(const ParametricModel     &model,
                      const std::vector<double> &prediction);

    /**
     * Weighted sensitivities of the predictions to the parameters
     * @p indices at @p values, by forward differences with each parameter's
     * step (backward at an upper bound); all runs go to the model at once.
     * @p base_prediction is the prediction at @p values.
     */
    Columns
    weighted_sensitivities(const ParametricModel           &model,
                           const std::vector<double>       &values,
                           const std::vector<unsigned int> &indices,
                           const std::vector<double>       &base_prediction);

    /**
     * Fit the parameters @p fitted of @p model, starting from @p start (a
     * full vector; the others stay at their values), with Ceres' bounded
     * Levenberg-Marquardt and the finite-difference Jacobian above; Ceres'
     * function and parameter tolerances are @p tolerance.
     */
    FitResult
    fit(const ParametricModel           &model,
        const std::vector<double>       &start,
        const std::vector<unsigned int> &fitted,
        const unsigned int               max_iterations = 100,
        const double                     tolerance      = 1e-12);
  } // namespace discrepancy
} // namespace rockcut

#endif
