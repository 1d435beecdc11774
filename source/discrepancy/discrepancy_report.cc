#include <rockcut/discrepancy/discrepancy_report.h>
#include <rockcut/discrepancy/observations.h>
#include <rockcut/postprocess/gnuplot.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

namespace rockcut
{
  namespace discrepancy
  {
    namespace
    {
      /** A value in its report unit with its error, e.g. "12.3 +- 0.4 deg". */
      std::string
      with_error(const ModelParameter &p,
                 const double          value,
                 const double          error)
      {
        std::ostringstream s;
        s << std::setprecision(5) << value * p.unit_factor << " +- "
          << std::setprecision(3) << error * p.unit_factor
          << (p.unit.empty() ? "" : " " + p.unit);
        return s.str();
      }

      /** The fitted parameters of a fit, one line each. */
      void
      print_fit(std::ostream          &out,
                const ParametricModel &model,
                const FitResult       &fit)
      {
        for (unsigned int c = 0; c < fit.fitted.size(); ++c)
          {
            const ModelParameter &p = model.parameters()[fit.fitted[c]];
            out << "  " << std::left << std::setw(50)
                << (p.effect.empty() ? p.name : p.effect + ": " + p.name)
                << with_error(p, fit.values[fit.fitted[c]], fit.errors[c])
                << "\n";
          }
        out << "  chi2 " << std::setprecision(6) << fit.chi2 << ", chi2/nu "
            << fit.chi2_per_dof() << (fit.converged ? "" : " (NOT CONVERGED)")
            << "\n";
      }

      /** The per-block table before and after. */
      void
      print_blocks(std::ostream &out, const WorkflowResult &result)
      {
        out << "  block        n   chi2/n before   chi2/n after   lag-1 "
               "autocorrelation before -> after\n";
        for (unsigned int b = 0; b < result.blocks_before.size(); ++b)
          {
            const auto &before = result.blocks_before[b];
            const auto &after  = result.blocks_after[b];
            out << "  " << std::left << std::setw(10) << before.block
                << std::right << std::setw(4) << before.n << std::setw(16)
                << std::setprecision(4) << before.chi2 / before.n
                << std::setw(15) << after.chi2 / after.n << std::setw(12)
                << std::setprecision(2) << before.autocorrelation << " -> "
                << after.autocorrelation << "\n";
          }
      }

      /** JSON string escaping of plain names. */
      std::string
      quoted(const std::string &s)
      {
        return "\"" + s + "\"";
      }
    } // namespace

    void
    write_report(const std::string     &directory,
                 const ParametricModel &model,
                 const WorkflowResult  &result,
                 const RunCounts       &counts)
    {
      std::ofstream out(directory + "discrepancy_report.txt");
      out << "rockcut discrepancy report\n\n"
          << model.observations().size() << " observations\n\n"
          << "Base fit (least squares, Ceres, weighted by 1/sigma):\n";
      print_fit(out, model, result.base_fit);
      out << "\nGap per block before:\n";
      print_blocks(out, result);
      for (unsigned int r = 0; r < result.rounds.size(); ++r)
        {
          const Round &round = result.rounds[r];
          out << "\nRound " << r + 1
              << ": score tests (z one-sided, projected off the fitted "
                 "parameters; Holm)\n"
              << "  effect                              status        z        "
                 "p        Holm   |J~|/|J|\n";
          for (const auto &s : round.scores)
            {
              out << "  " << std::left << std::setw(36) << s.effect
                  << std::setw(13) << s.status << std::right;
              if (s.status == "tested" || s.status == "ALIASED")
                out << std::setw(8) << std::setprecision(3) << s.score.z
                    << std::setw(10) << std::setprecision(2) << s.score.p_value
                    << std::setw(10) << s.holm_threshold << std::setw(9)
                    << s.score.unaliased_fraction;
              if (s.significant)
                out << "  significant";
              for (const auto &a : s.aliases)
                out << "  with " << a;
              out << "\n";
            }
          if (round.chosen.empty())
            out << "  nothing significant: stop\n";
          else
            out << "  refit with '" << round.chosen << "': chi2 drop "
                << std::setprecision(5) << round.likelihood_ratio
                << ", Delta BIC " << round.delta_bic << ": "
                << (round.accepted ? "accepted" : "rejected, stop") << "\n";
          for (const auto &d : round.dropped)
            out << "  backward pass: dropped '" << d << "' (redundant)\n";
        }
      out << "\nFinal fit:\n";
      print_fit(out, model, result.final_fit);
      out << "\nGap per block before and after:\n";
      print_blocks(out, result);
      out << "\nchi2/nu " << std::setprecision(4) << result.chi2_per_dof_before
          << " -> " << result.chi2_per_dof_after
          << " (noise band <= " << result.noise_band
          << ")\nverdict: " << result.verdict << "\n\n"
          << counts.runs << " forward runs (" << counts.cache_hits
          << " more from the cache) on " << counts.ranks << " rank(s) in "
          << std::setprecision(3) << counts.seconds << " s\n";
    }

    void
    write_json(const std::string     &directory,
               const ParametricModel &model,
               const WorkflowResult  &result,
               const RunCounts       &counts)
    {
      std::ofstream out(directory + "discrepancy.json");
      out << std::setprecision(10) << "{\n  \"named_effects\": [";
      for (unsigned int i = 0; i < result.named_effects.size(); ++i)
        out << (i ? ", " : "") << quoted(result.named_effects[i]);
      out << "],\n  \"tentative_effects\": [";
      for (unsigned int i = 0; i < result.tentative_effects.size(); ++i)
        out << (i ? ", " : "") << quoted(result.tentative_effects[i]);
      out << "],\n  \"chi2_per_dof_before\": " << result.chi2_per_dof_before
          << ",\n  \"chi2_per_dof_after\": " << result.chi2_per_dof_after
          << ",\n  \"noise_band\": " << result.noise_band
          << ",\n  \"verdict\": " << quoted(result.verdict)
          << ",\n  \"fitted\": [";
      const FitResult &fit = result.final_fit;
      for (unsigned int c = 0; c < fit.fitted.size(); ++c)
        {
          const ModelParameter &p = model.parameters()[fit.fitted[c]];
          out << (c ? "," : "") << "\n    {\"name\": " << quoted(p.name)
              << ", \"effect\": " << quoted(p.effect)
              << ", \"value_SI\": " << fit.values[fit.fitted[c]]
              << ", \"standard_error_SI\": " << fit.errors[c]
              << ", \"unit\": " << quoted(p.unit) << ", \"value_in_unit\": "
              << fit.values[fit.fitted[c]] * p.unit_factor << "}";
        }
      out << "\n  ],\n  \"blocks\": [";
      for (unsigned int b = 0; b < result.blocks_before.size(); ++b)
        out << (b ? "," : "")
            << "\n    {\"block\": " << quoted(result.blocks_before[b].block)
            << ", \"n\": " << result.blocks_before[b].n
            << ", \"chi2_before\": " << result.blocks_before[b].chi2
            << ", \"chi2_after\": " << result.blocks_after[b].chi2 << "}";
      out << "\n  ],\n  \"rounds\": " << result.rounds.size()
          << ",\n  \"forward_runs\": " << counts.runs
          << ",\n  \"cache_hits\": " << counts.cache_hits
          << ",\n  \"ranks\": " << counts.ranks
          << ",\n  \"wall_time_s\": " << counts.seconds << "\n}\n";
    }

    std::string
    write_plots(const std::string     &directory,
                const ParametricModel &model,
                const WorkflowResult  &result)
    {
      const auto &obs       = model.observations();
      const auto  predicted = [&](const FitResult &fit, const unsigned int i) {
        return obs[i].value - fit.residual[i] * obs[i].sigma;
      };
      std::set<std::string> tests;
      for (const auto &o : obs)
        tests.insert(o.test_id);
      for (const std::string &test : tests)
        {
          const std::string name = "discrepancy_" + test;
          std::ofstream     csv(directory + name + ".csv");
          csv << "channel,axial_strain,data,sigma,base_model,final_model\n"
              << std::setprecision(10);
          for (unsigned int i = 0; i < obs.size(); ++i)
            if (obs[i].test_id == test)
              {
                const double scale =
                  obs[i].channel == "deviatoric_stress" ? 1e-6 : 1;
                csv << obs[i].channel << ',' << obs[i].x << ','
                    << obs[i].value * scale << ',' << obs[i].sigma * scale
                    << ',' << predicted(result.base_fit, i) * scale << ','
                    << predicted(result.final_fit, i) * scale << '\n';
              }
          std::ofstream gp(directory + name + ".gp");
          bool          cutting = false;
          for (const auto &o : obs)
            cutting =
              cutting || (o.test_id == test && is_cutting_channel(o.channel));
          if (cutting)
            gp << postprocess::gnuplot_header(name,
                                              "cutting test " + test +
                                                ": data, base and final model",
                                              "window mean",
                                              "force (N)")
               << "set xrange [-0.5:1.5]\nset key outside\n"
               << "plot '" << name
               << ".csv' every ::1 using ($0):3:4:xtic(1) with yerrorbars pt 7 "
                  "ps 1 title 'data', '' every ::1 using ($0):5 with points pt "
                  "4 ps 2 title 'base model', '' every ::1 using ($0):6 with "
                  "points pt 6 ps 2 title 'final model'\n";
          else
            gp
              << postprocess::gnuplot_header(name,
                                             "test " + test +
                                               ": data, base and final model",
                                             "axial strain",
                                             "deviatoric stress (MPa)")
              << "plot '" << name
              << ".csv' every ::1 using (strcol(1) eq 'deviatoric_stress' ? $2 : "
                 "1/0):3:4 with yerrorbars pt 7 ps 0.5 title 'data', '' "
                 "every ::1 using (strcol(1) eq 'deviatoric_stress' ? $2 : 1/0):5 "
                 "with lines lw 2 dt 2 title 'base model', '' every ::1 using "
                 "(strcol(1) eq 'deviatoric_stress' ? $2 : 1/0):6 with lines lw 2 "
                 "title 'final model'\n";
          csv.close();
          gp.close();
          const std::string failure = postprocess::run_gnuplot(directory, name);
          if (!failure.empty())
            return failure;
        }
      return "";
    }
  } // namespace discrepancy
} // namespace rockcut
