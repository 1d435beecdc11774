#include <rockcut/discrepancy/workflow.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace rockcut
{
  namespace discrepancy
  {
    std::vector<BlockMisfit>
    block_misfits(const ParametricModel     &model,
                  const std::vector<double> &residual)
    {
      const auto                        &obs = model.observations();
      std::map<std::string, BlockMisfit> blocks;
      std::map<std::string, double>      lagged;
      for (unsigned int i = 0; i < obs.size(); ++i)
        {
          BlockMisfit &b = blocks[obs[i].block];
          b.block        = obs[i].block;
          ++b.n;
          b.chi2 += residual[i] * residual[i];
          if (i > 0 && obs[i - 1].block == obs[i].block &&
              obs[i - 1].test_id == obs[i].test_id &&
              obs[i - 1].channel == obs[i].channel)
            lagged[obs[i].block] += residual[i] * residual[i - 1];
        }
      std::vector<BlockMisfit> result;
      for (auto &[name, b] : blocks)
        {
          b.autocorrelation = b.chi2 > 0 ? lagged[name] / b.chi2 : 0;
          result.push_back(b);
        }
      return result;
    }

    namespace
    {
      /** The predictions behind a fit's weighted residual. */
      std::vector<double>
      predictions_of(const ParametricModel &model, const FitResult &fit)
      {
        const auto         &obs = model.observations();
        std::vector<double> p(obs.size());
        for (unsigned int i = 0; i < obs.size(); ++i)
          p[i] = obs[i].value - fit.residual[i] * obs[i].sigma;
        return p;
      }

      /** The parameter indices of @p effect. */
      std::vector<unsigned int>
      indices_of(const ParametricModel &model, const std::string &effect)
      {
        std::vector<unsigned int> indices;
        for (unsigned int i = 0; i < model.parameters().size(); ++i)
          if (model.parameters()[i].effect == effect)
            indices.push_back(i);
        return indices;
      }

      /** Score every candidate effect parameter not yet in the model. */
      std::vector<CandidateScore>
      score_candidates(const ParametricModel       &model,
                       const FitResult             &current,
                       const std::set<std::string> &in_model,
                       const WorkflowOptions       &options)
      {
        const auto                 &parameters = model.parameters();
        std::vector<CandidateScore> scores;
        std::vector<unsigned int>   ready;
        for (unsigned int i = 0; i < parameters.size(); ++i)
          {
            const ModelParameter &p = parameters[i];
            if (p.effect.empty() || in_model.count(p.effect))
              continue;
            CandidateScore s;
            s.effect    = p.effect;
            s.parameter = i;
            for (const std::string &needed : p.prerequisites)
              if (!in_model.count(needed))
                s.status = "needs " + needed;
            if (s.status.empty())
              ready.push_back(scores.size());
            scores.push_back(s);
          }
        std::vector<unsigned int> columns;
        for (const unsigned int k : ready)
          columns.push_back(scores[k].parameter);
        const Columns sensitivities = weighted_sensitivities(
          model, current.values, columns, predictions_of(model, current));
        for (unsigned int c = 0; c < ready.size(); ++c)
          {
            CandidateScore &s    = scores[ready[c]];
            const double    h    = parameters[s.parameter].step;
            const double    norm = std::sqrt(sum_of_squares(sensitivities[c]));
            if (!std::isfinite(norm))
              {
                s.status = "RUN FAILED";
                continue;
              }
            if (norm * h < options.testable_threshold)
              {
                s.status = "NOT TESTABLE";
                continue;
              }
            s.score =
              score_test(current.residual, current.jacobian, sensitivities[c]);
            if (s.score.unaliased_fraction < options.aliasing_threshold)
              {
                s.status = "ALIASED";
                for (unsigned int j = 0; j < s.score.alias_weights.size(); ++j)
                  if (std::abs(s.score.alias_weights[j]) > 0.3)
                    s.aliases.push_back(parameters[current.fitted[j]].name);
                continue;
              }
            s.status = "tested";
          }
        // Candidates in order of decreasing z: p = 1 - Phi(z) underflows to
        // 0 for large z, and the order breaks those ties.
        std::vector<unsigned int> tested;
        for (unsigned int k = 0; k < scores.size(); ++k)
          if (scores[k].status == "tested")
            tested.push_back(k);
        std::stable_sort(tested.begin(),
                         tested.end(),
                         [&](const unsigned int a, const unsigned int b) {
                           return scores[a].score.z > scores[b].score.z;
                         });
        std::vector<double> p_values;
        for (const unsigned int k : tested)
          p_values.push_back(scores[k].score.p_value);
        const auto significant =
          holm_significant(p_values, options.significance);
        std::vector<unsigned int> order(tested.size());
        for (unsigned int i = 0; i < order.size(); ++i)
          order[i] = i;
        std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) {
          return p_values[a] < p_values[b];
        });
        for (unsigned int rank = 0; rank < order.size(); ++rank)
          scores[tested[order[rank]]].holm_threshold =
            options.significance / (order.size() - rank);
        for (const unsigned int i : significant)
          scores[tested[i]].significant = true;
        // most significant first among the significant ones
        std::stable_sort(scores.begin(),
                         scores.end(),
                         [](const CandidateScore &a, const CandidateScore &b) {
                           return a.significant && b.significant ?
                                    a.score.z > b.score.z :
                                    a.significant > b.significant;
                         });
        return scores;
      }

      /** The fit of @p model with the effect @p effect removed. */
      FitResult
      fit_without(const ParametricModel           &model,
                  const FitResult                 &current,
                  const std::vector<unsigned int> &active,
                  const std::string               &effect,
                  const WorkflowOptions           &options,
                  std::vector<unsigned int>       &reduced)
      {
        const auto          removed = indices_of(model, effect);
        std::vector<double> start   = current.values;
        reduced.clear();
        for (const unsigned int i : active)
          if (std::find(removed.begin(), removed.end(), i) == removed.end())
            reduced.push_back(i);
        for (const unsigned int i : removed)
          start[i] = 0;
        return fit(
          model, start, reduced, options.max_iterations, options.fit_tolerance);
      }
      /**
       * The starts of a refit with the parameters @p added of a new
       * effect: the current fit with the new parameters at their step, at
       * 10 % and at 30 % of their upper bound (a damage cap or a hardening
       * modulus can leave a local minimum near zero), without repeats.
       * With @p screen only the start of least misfit is returned (all
       * starts are predicted in one batch).
       */
      std::vector<std::vector<double>>
      refit_starts(const ParametricModel           &model,
                   const FitResult                 &current,
                   const std::vector<unsigned int> &added,
                   const bool                       screen)
      {
        std::vector<std::vector<double>> starts;
        for (const double fraction : {0.0, 0.1, 0.3})
          {
            std::vector<double> start = current.values;
            for (const unsigned int i : added)
              {
                const ModelParameter &p = model.parameters()[i];
                start[i]                = std::max(p.step, fraction * p.upper);
              }
            if (std::find(starts.begin(), starts.end(), start) == starts.end())
              starts.push_back(start);
          }
        if (!screen || starts.size() == 1)
          return starts;
        const auto   predictions = model.predict(starts);
        unsigned int best        = 0;
        double       best_chi2   = std::numeric_limits<double>::infinity();
        for (unsigned int s = 0; s < starts.size(); ++s)
          {
            const double chi2 =
              sum_of_squares(weighted_residual(model, predictions[s]));
            if (std::isfinite(chi2) && chi2 < best_chi2)
              {
                best      = s;
                best_chi2 = chi2;
              }
          }
        return {starts[best]};
      }

      /**
       * Refit with the parameters @p added of a new effect from the starts
       * of refit_starts(); the best fit is kept.
       */
      FitResult
      refit_with(const ParametricModel           &model,
                 const FitResult                 &current,
                 const std::vector<unsigned int> &extended,
                 const std::vector<unsigned int> &added,
                 const WorkflowOptions           &options)
      {
        FitResult best;
        bool      first = true;
        for (const auto &start :
             refit_starts(model, current, added, options.screen_refit_starts))
          {
            FitResult trial = fit(model,
                                  start,
                                  extended,
                                  options.max_iterations,
                                  options.fit_tolerance);
            if (first || (std::isfinite(trial.chi2) && trial.chi2 < best.chi2))
              best = trial;
            first = false;
          }
        return best;
      }
    } // namespace

    WorkflowResult
    run_workflow(const ParametricModel &model, const WorkflowOptions &options)
    {
      const auto               &parameters = model.parameters();
      std::vector<unsigned int> active;
      std::vector<double>       start;
      for (unsigned int i = 0; i < parameters.size(); ++i)
        {
          start.push_back(parameters[i].start);
          if (parameters[i].effect.empty())
            active.push_back(i);
        }
      WorkflowResult result;
      result.base_fit = fit(
        model, start, active, options.max_iterations, options.fit_tolerance);
      FitResult    current  = result.base_fit;
      const double n_obs    = model.observations().size();
      const double critical = chi2_upper_quantile(2 * options.significance, 1);
      std::set<std::string> in_model;
      for (unsigned int r = 0; r < options.max_rounds; ++r)
        {
          Round round;
          round.scores = score_candidates(model, current, in_model, options);
          if (round.scores.empty() || !round.scores.front().significant)
            {
              result.rounds.push_back(round);
              break;
            }
          const CandidateScore &best         = round.scores.front();
          round.chosen                       = best.effect;
          std::vector<unsigned int> extended = active;
          for (const unsigned int i : indices_of(model, best.effect))
            extended.push_back(i);
          const FitResult refit = refit_with(
            model, current, extended, indices_of(model, best.effect), options);
          round.likelihood_ratio = current.chi2 - refit.chi2;
          round.delta_bic        = -round.likelihood_ratio +
                            std::log(n_obs) * (extended.size() - active.size());
          round.accepted =
            round.likelihood_ratio > critical && round.delta_bic < 0;
          if (!round.accepted)
            {
              result.rounds.push_back(round);
              break;
            }
          current = refit;
          active  = extended;
          in_model.insert(best.effect);
          result.named_effects.push_back(best.effect);
          // Backward pass: drop earlier effects the new one made redundant.
          for (const std::string &earlier :
               std::vector<std::string>(result.named_effects.begin(),
                                        result.named_effects.end() - 1))
            {
              std::vector<unsigned int> reduced;
              const FitResult           without =
                fit_without(model, current, active, earlier, options, reduced);
              const double k = active.size() - reduced.size();
              if (without.chi2 - current.chi2 < critical ||
                  without.chi2 - current.chi2 < std::log(n_obs) * k)
                {
                  current = without;
                  active  = reduced;
                  in_model.erase(earlier);
                  result.named_effects.erase(
                    std::find(result.named_effects.begin(),
                              result.named_effects.end(),
                              earlier));
                  round.dropped.push_back(earlier);
                }
            }
          result.rounds.push_back(round);
        }
      result.final_fit     = current;
      result.blocks_before = block_misfits(model, result.base_fit.residual);
      result.blocks_after  = block_misfits(model, current.residual);
      result.chi2_per_dof_before = result.base_fit.chi2_per_dof();
      result.chi2_per_dof_after  = current.chi2_per_dof();
      const double nu            = n_obs - current.fitted.size();
      result.noise_band          = 1 + 3 * std::sqrt(2 / std::max(nu, 1.0));
      result.consistent_with_noise =
        result.chi2_per_dof_after <= result.noise_band;
      if (result.consistent_with_noise)
        result.verdict = "consistent with noise";
      else
        {
          std::string blocks;
          for (const auto &b : result.blocks_after)
            if (b.chi2 / b.n > 1 + 3 * std::sqrt(2.0 / b.n))
              blocks += (blocks.empty() ? "" : ", ") + b.block;
          result.verdict = "UNEXPLAINED discrepancy in blocks " +
                           (blocks.empty() ? std::string("(all)") : blocks);
          // An effect that improves the fit of a model which still misses
          // the data is no explanation: it is only a tentative name.
          result.tentative_effects = result.named_effects;
          result.named_effects.clear();
        }
      return result;
    }
  } // namespace discrepancy
} // namespace rockcut
