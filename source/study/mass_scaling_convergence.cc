#include <rockcut/study/mass_scaling_convergence.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace rockcut
{
  namespace study
  {
    std::vector<MassScalingComparison>
    compare_mass_scaling(const std::vector<CaseResult> &results,
                         const double                   tolerance)
    {
      std::vector<MassScalingComparison> comparisons;
      for (unsigned int i = 1; i < results.size(); ++i)
        {
          const CaseResult &a = results[i - 1], &b = results[i];
          const StudyCase  &ca = a.configuration, &cb = b.configuration;
          if (!same_geometry_and_pressure(ca, cb) ||
              ca.groove_levels != cb.groove_levels ||
              !(cb.mass_scaling_factor < ca.mass_scaling_factor) ||
              a.status != "ok" || b.status != "ok")
            continue;
          MassScalingComparison c;
          static_cast<CaseChanges &>(c) = case_changes(a, b);
          c.heavier                     = a;
          c.lighter                     = b;
          const std::string v =
            objectivity_verdict(c.mse.first, c.mse.second, tolerance);
          c.verdict = v == "objective"     ? "converged" :
                      v == "not objective" ? "not converged" :
                                             v;
          comparisons.push_back(c);
        }
      return comparisons;
    }

    void
    write_mass_scaling_csv(
      const std::string                        &filename,
      const std::vector<MassScalingComparison> &comparisons)
    {
      std::ofstream out(filename);
      out << "chamfer_size_m,back_rake_deg,confining_pressure_Pa,"
             "groove_levels,heavier_factor,lighter_factor,placements,"
             "heavier_mse_MPa,lighter_mse_MPa,mse_change_percent,"
             "mse_change_error_percent,mse_nominal_change_percent,"
             "cutting_force_change_percent,cutting_force_change_error_percent,"
             "normal_force_change_percent,normal_force_change_error_percent,"
             "heavier_damping_share,lighter_damping_share,verdict\n"
          << std::setprecision(9);
      for (const MassScalingComparison &c : comparisons)
        {
          const StudyCase &g = c.heavier.configuration;
          out << g.chamfer_size << ',' << g.back_rake_angle * 180 / M_PI << ','
              << g.confining_pressure << ',' << g.groove_levels << ','
              << g.mass_scaling_factor << ','
              << c.lighter.configuration.mass_scaling_factor << ','
              << c.lighter.n_placements << ',' << c.heavier.mse / 1e6 << ','
              << c.lighter.mse / 1e6;
          write_changes(out, c);
          out << ',' << c.heavier.damping_share << ','
              << c.lighter.damping_share << ',' << c.verdict << '\n';
        }
    }

    void
    print_mass_scaling(std::ostream                             &out,
                       const std::vector<MassScalingComparison> &comparisons,
                       const double                              tolerance,
                       const bool                                test_output)
    {
      out << "mass-scaling convergence (changes from one multiple to the "
             "next, smaller one, +- the standard error over the mesh "
             "placements; tolerance "
          << 100 * tolerance << " % on the MSE)\n"
          << "chamfer  back-rake  multiples        MSE change   nominal MSE"
             "         Fc change         Fn change  damping shares"
          << (test_output ? "" : "  verdict") << "\n";
      for (const MassScalingComparison &c : comparisons)
        {
          // One cut per multiple has no standard error to print.
          const bool         errors = c.lighter.n_placements > 1;
          const StudyCase   &g      = c.heavier.configuration;
          std::ostringstream shares;
          shares << std::fixed << std::setprecision(3) << std::setw(7)
                 << c.heavier.damping_share << " ->" << std::setw(6)
                 << c.lighter.damping_share;
          out << std::setprecision(4) << std::setw(5) << g.chamfer_size / 0.0254
              << " in" << std::setw(7) << g.back_rake_angle * 180 / M_PI
              << " deg" << std::setw(7) << g.mass_scaling_factor << " -> "
              << std::setw(5) << c.lighter.configuration.mass_scaling_factor
              << "  " << format_changes(c, errors) << "  " << shares.str();
          if (!test_output)
            out << "  " << c.verdict;
          out << "\n";
        }
    }
  } // namespace study
} // namespace rockcut
