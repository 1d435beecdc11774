#include <rockcut/parameters/units.h>
#include <rockcut/study/objectivity.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace rockcut
{
  namespace study
  {
    std::pair<double, double>
    relative_change(const double a,
                    const double error_a,
                    const double b,
                    const double error_b)
    {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      if (a == 0 || !std::isfinite(a) || !std::isfinite(b))
        return {nan, nan};
      const double ratio      = b / a;
      const double relative_b = b != 0 ? error_b / b : 0;
      return {ratio - 1,
              std::abs(ratio) * std::sqrt(error_a * error_a / (a * a) +
                                          relative_b * relative_b)};
    }

    CaseChanges
    case_changes(const CaseResult &a, const CaseResult &b)
    {
      CaseChanges c;
      c.mse           = relative_change(a.mse, a.mse_error, b.mse, b.mse_error);
      c.mse_nominal   = relative_change(a.mse_nominal, 0, b.mse_nominal, 0);
      c.cutting_force = relative_change(a.cutting_force,
                                        a.cutting_force_error,
                                        b.cutting_force,
                                        b.cutting_force_error);
      c.normal_force  = relative_change(a.normal_force,
                                       a.normal_force_error,
                                       b.normal_force,
                                       b.normal_force_error);
      return c;
    }

    std::string
    format_change(const std::pair<double, double> &v, const bool errors)
    {
      std::ostringstream s;
      s << std::fixed << std::setprecision(1) << std::setw(6) << 100 * v.first;
      if (errors)
        s << " +- " << std::setw(4) << 100 * v.second;
      s << " %";
      return s.str();
    }

    std::string
    format_changes(const CaseChanges &c, const bool errors)
    {
      std::ostringstream nominal, s;
      nominal << std::fixed << std::setprecision(1) << std::setw(6)
              << 100 * c.mse_nominal.first << " %";
      s << format_change(c.mse, errors) << "  " << std::setw(12)
        << nominal.str() << "  " << format_change(c.cutting_force, errors)
        << "  " << format_change(c.normal_force, errors);
      return s.str();
    }

    void
    write_changes(std::ostream &out, const CaseChanges &c)
    {
      out << ',' << 100 * c.mse.first << ',' << 100 * c.mse.second << ','
          << 100 * c.mse_nominal.first;
      for (const auto *change : {&c.cutting_force, &c.normal_force})
        out << ',' << 100 * change->first << ',' << 100 * change->second;
    }

    bool
    same_geometry_and_pressure(const StudyCase &a, const StudyCase &b)
    {
      return a.chamfer_size == b.chamfer_size &&
             a.back_rake_angle == b.back_rake_angle &&
             a.confining_pressure == b.confining_pressure;
    }

    std::string
    objectivity_verdict(const double change,
                        const double error,
                        const double tolerance)
    {
      if (!std::isfinite(change) || !std::isfinite(error))
        return "undecided";
      if (std::abs(change) + 2 * error < tolerance)
        return "objective";
      if (std::abs(change) - 2 * error > tolerance)
        return "not objective";
      return "undecided";
    }

    std::vector<LevelComparison>
    compare_levels(const std::vector<CaseResult> &results,
                   const double                   tolerance)
    {
      std::vector<LevelComparison> comparisons;
      for (unsigned int i = 1; i < results.size(); ++i)
        {
          const CaseResult &a = results[i - 1], &b = results[i];
          const StudyCase  &ca = a.configuration, &cb = b.configuration;
          if (!same_geometry_and_pressure(ca, cb) ||
              ca.mass_scaling_factor != cb.mass_scaling_factor ||
              ca.groove_levels >= cb.groove_levels || a.status != "ok" ||
              b.status != "ok")
            continue;
          LevelComparison c;
          static_cast<CaseChanges &>(c) = case_changes(a, b);
          c.coarse                      = a;
          c.fine                        = b;
          c.verdict = objectivity_verdict(c.mse.first, c.mse.second, tolerance);
          comparisons.push_back(c);
        }
      return comparisons;
    }

    void
    write_objectivity_csv(const std::string                  &filename,
                          const std::vector<LevelComparison> &comparisons)
    {
      std::ofstream out(filename);
      out << "chamfer_size_m,back_rake_deg,coarse_level,fine_level,"
             "coarse_dofs,fine_dofs,placements,coarse_mse_MPa,fine_mse_MPa,"
             "mse_change_percent,mse_change_error_percent,"
             "mse_nominal_change_percent,cutting_force_change_percent,"
             "cutting_force_change_error_percent,normal_force_change_percent,"
             "normal_force_change_error_percent,verdict,confining_pressure_Pa\n"
          << std::setprecision(9);
      for (const LevelComparison &c : comparisons)
        {
          const StudyCase &g = c.coarse.configuration;
          out << g.chamfer_size << ',' << g.back_rake_angle * 180 / M_PI << ','
              << g.groove_levels << ',' << c.fine.configuration.groove_levels
              << ',' << c.coarse.n_dofs << ',' << c.fine.n_dofs << ','
              << c.fine.n_placements << ',' << c.coarse.mse / 1e6 << ','
              << c.fine.mse / 1e6;
          write_changes(out, c);
          out << ',' << c.verdict << ',' << g.confining_pressure << '\n';
        }
    }

    void
    print_objectivity(std::ostream                       &out,
                      const std::vector<LevelComparison> &comparisons,
                      const double                        tolerance,
                      const bool                          test_output)
    {
      // A study over several pressures names each row's pressure.
      bool several_pressures = false;
      for (const LevelComparison &c : comparisons)
        several_pressures =
          several_pressures ||
          c.coarse.configuration.confining_pressure !=
            comparisons[0].coarse.configuration.confining_pressure;
      const double psi =
        units::parse_quantity("1 psi", units::Quantity::pressure);
      out << "mesh objectivity (changes from one groove level to the next, "
             "+- the standard error over the mesh placements; tolerance "
          << 100 * tolerance << " % on the MSE)\n"
          << "chamfer  back-rake  levels        MSE change   nominal MSE"
             "         Fc change         Fn change"
          << (test_output ? "" : "  verdict") << "\n";
      for (const LevelComparison &c : comparisons)
        {
          // One cut per level has no standard error to print.
          const bool       errors = c.fine.n_placements > 1;
          const StudyCase &g      = c.coarse.configuration;
          out << std::setprecision(4) << std::setw(5) << g.chamfer_size / 0.0254
              << " in" << std::setw(7) << g.back_rake_angle * 180 / M_PI
              << " deg" << std::setw(5) << g.groove_levels << " -> "
              << std::setw(2) << c.fine.configuration.groove_levels << "  "
              << format_changes(c, errors);
          if (several_pressures)
            out << "  at " << g.confining_pressure / psi << " psi";
          if (!test_output)
            out << "  " << c.verdict;
          out << "\n";
        }
    }
  } // namespace study
} // namespace rockcut
