#ifndef rockcut_discrepancy_workflow_h
#define rockcut_discrepancy_workflow_h

#include <rockcut/discrepancy/least_squares.h>
#include <rockcut/discrepancy/parametric_model.h>
#include <rockcut/discrepancy/score_test.h>

#include <string>
#include <vector>

namespace rockcut
{
  namespace discrepancy
  {
    /** Settings of the search. */
    struct WorkflowOptions
    {
      /** Family-wise significance level of the score tests (Holm). */
      double significance = 0.01;
      /** Largest number of forward rounds. */
      unsigned int max_rounds = 6;
      /**
       * A candidate whose step changes no observation by more than this
       * many sigmas (root sum of squares) is NOT TESTABLE.
       */
      double testable_threshold = 1e-3;
      /** |J~|/|J| below this is ALIASED with the fitted parameters. */
      double aliasing_threshold = 0.05;
      /** Levenberg-Marquardt iterations per fit. */
      unsigned int max_iterations = 100;
      /** Ceres' function and parameter tolerance of each fit. */
      double fit_tolerance = 1e-10;
      /**
       * How a refit with a new effect uses its starts (the new parameters
       * at their step, at 10 % and at 30 % of their upper bound): false
       * fits from each and keeps the best fit; true evaluates the misfit
       * at each start (one batch of runs) and fits from the best start
       * only, about three times cheaper when runs are expensive.
       */
      bool screen_refit_starts = false;
    };

    /** The score test of one candidate in one round. */
    struct CandidateScore
    {
      /** Effect and parameter index. */
      std::string  effect;
      unsigned int parameter = 0;
      /** tested, NOT TESTABLE, ALIASED, or "needs ..." (prerequisite). */
      std::string status;
      /** The score test (valid when tested or aliased). */
      ScoreResult score;
      /** Fitted parameters that mimic the effect (when ALIASED). */
      std::vector<std::string> aliases;
      /** Holm's threshold at this candidate's rank, if tested. */
      double holm_threshold = 0;
      /** Significant after the Holm correction. */
      bool significant = false;
    };

    /** One forward round and its backward pass. */
    struct Round
    {
      std::vector<CandidateScore> scores;
      /** The effect refitted in this round ("" if none was significant). */
      std::string chosen;
      /** chi^2 before - after the refit. */
      double likelihood_ratio = 0;
      /** Delta BIC of adding it (negative favours it). */
      double delta_bic = 0;
      /** Whether it was accepted. */
      bool accepted = false;
      /** Effects dropped by the backward pass. */
      std::vector<std::string> dropped;
    };

    /** chi^2 of one block of observations. */
    struct BlockMisfit
    {
      std::string  block;
      unsigned int n    = 0;
      double       chi2 = 0;
      /** Lag-1 autocorrelation of the residuals along each curve. */
      double autocorrelation = 0;
    };

    /** The outcome of the workflow. */
    struct WorkflowResult
    {
      FitResult          base_fit;
      FitResult          final_fit;
      std::vector<Round> rounds;
      /**
       * The effects named: accepted in turn and, together, leaving a misfit
       * within the noise band. When the final misfit stays outside it, the
       * accepted effects did not explain the data and are not named.
       */
      std::vector<std::string> named_effects;
      /**
       * The effects accepted by their likelihood-ratio tests while the final
       * misfit stayed outside the noise band (a model missing something the
       * library does not hold): reported, not named.
       */
      std::vector<std::string> tentative_effects;
      std::vector<BlockMisfit> blocks_before, blocks_after;
      double                   chi2_per_dof_before = 0, chi2_per_dof_after = 0;
      /** Upper end of the noise band of chi^2/nu at the end. */
      double noise_band = 0;
      /** "consistent with noise" or "UNEXPLAINED discrepancy in blocks ...". */
      std::string verdict;
      /** Whether the final misfit is within the noise band. */
      bool consistent_with_noise = false;
    };

    /**
     * Find the effects the model is missing: fit the base parameters, then
     * repeat score tests of every candidate effect (projected off the
     * fitted parameters, Holm-corrected, one-sided), refit with the most
     * significant one, accept it by a likelihood-ratio test and Delta BIC,
     * drop earlier effects that became redundant, and stop when nothing is
     * significant. The verdict compares chi^2/nu with its noise band
     * 1 + 3 sqrt(2/nu).
     */
    WorkflowResult
    run_workflow(const ParametricModel &model, const WorkflowOptions &options);

    /** chi^2, count and lag-1 residual autocorrelation per block. */
    std::vector<BlockMisfit>
    block_misfits(const ParametricModel     &model,
                  const std::vector<double> &residual);
  } // namespace discrepancy
} // namespace rockcut

#endif
