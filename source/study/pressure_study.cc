#include <rockcut/parameters/units.h>
#include <rockcut/postprocess/study_figures.h>
#include <rockcut/study/objectivity.h>
#include <rockcut/study/pressure_study.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace rockcut
{
  namespace study
  {
    CorrespondingStates
    CorrespondingStates::from_material(
      const material::MaterialParameters &material)
    {
      const auto         &yield = material.yield;
      const double        phi   = yield.friction_angle;
      CorrespondingStates states;
      if (yield.surface == material::YieldSurface::drucker_prager &&
          yield.match == material::ConeMatch::none)
        {
          // q - p tan(beta) = (1 - tan(beta)/3) sigma_c in triaxial
          // compression: sigma_1 = sigma_c + sigma_3 (3 + 2t)/(3 - t).
          const double t             = std::tan(phi);
          states.passive_coefficient = (3 + 2 * t) / (3 - t);
        }
      else
        states.passive_coefficient = (1 + std::sin(phi)) / (1 - std::sin(phi));
      const bool cohesion =
        yield.strength_input == material::StrengthInput::cohesion;
      states.ucs =
        material.hardening.table.back().second *
        (cohesion ? material::mohr_coulomb_sigma_c_per_cohesion(phi) : 1.0);
      return states;
    }

    double
    CorrespondingStates::factor(const double p, const double p0) const
    {
      const double slope = (passive_coefficient - 1) / ucs;
      return (1 + slope * p) / (1 + slope * p0);
    }

    namespace
    {
      /** Whether two cases have the same geometry and groove level. */
      bool
      same_group(const StudyCase &a, const StudyCase &b)
      {
        return a.chamfer_size == b.chamfer_size &&
               a.back_rake_angle == b.back_rake_angle &&
               a.groove_levels == b.groove_levels;
      }

      /** The rows of one group, sorted by the pressure, with the bound. */
      std::vector<PressureRow>
      group_rows(std::vector<CaseResult>    group,
                 const CorrespondingStates &states)
      {
        std::stable_sort(group.begin(),
                         group.end(),
                         [](const CaseResult &a, const CaseResult &b) {
                           return a.configuration.confining_pressure <
                                  b.configuration.confining_pressure;
                         });
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const auto   anchor =
          std::find_if(group.begin(), group.end(), [](const CaseResult &r) {
            return r.status == "ok" && std::isfinite(r.mse);
          });
        std::vector<PressureRow> rows;
        for (const CaseResult &r : group)
          {
            PressureRow row;
            row.result          = r;
            row.anchor_pressure = row.anchor_mse = row.anchor_error =
              row.factor = row.bound = row.bound_error = row.ratio =
                row.ratio_error                        = nan;
            if (anchor != group.end())
              {
                row.anchor_pressure = anchor->configuration.confining_pressure;
                row.anchor_mse      = anchor->mse;
                row.anchor_error    = anchor->mse_error;
                row.factor = states.factor(r.configuration.confining_pressure,
                                           row.anchor_pressure);
                row.bound  = row.anchor_mse * row.factor;
                row.bound_error      = row.anchor_error * row.factor;
                const bool is_anchor = &r == &*anchor;
                const auto change    = relative_change(row.bound,
                                                    row.bound_error,
                                                    r.mse,
                                                    r.mse_error);
                row.ratio            = is_anchor ? 1.0 : 1 + change.first;
                row.ratio_error      = is_anchor ? 0.0 : change.second;
                if (r.status != "ok")
                  row.ratio = row.ratio_error = nan;
              }
            rows.push_back(row);
          }
        return rows;
      }
    } // namespace

    std::vector<PressureRow>
    pressure_rows(const std::vector<CaseResult> &results,
                  const CorrespondingStates     &states)
    {
      std::vector<PressureRow> rows;
      std::vector<bool>        done(results.size(), false);
      for (unsigned int i = 0; i < results.size(); ++i)
        if (!done[i])
          {
            std::vector<CaseResult> group;
            for (unsigned int j = i; j < results.size(); ++j)
              if (same_group(results[i].configuration,
                             results[j].configuration))
                {
                  group.push_back(results[j]);
                  done[j] = true;
                }
            for (const PressureRow &row : group_rows(group, states))
              rows.push_back(row);
          }
      return rows;
    }

    void
    write_pressure_csv(const std::string              &filename,
                       const std::vector<PressureRow> &rows,
                       const CorrespondingStates      &states)
    {
      std::ofstream out(filename);
      out << "chamfer_size_m,back_rake_deg,groove_levels,"
             "confining_pressure_Pa,placements,status,mse_MPa,mse_error_MPa,"
             "anchor_pressure_Pa,bound_factor,mse_bound_MPa,"
             "mse_bound_error_MPa,measured_over_bound,"
             "measured_over_bound_error,ucs_MPa,passive_coefficient\n"
          << std::setprecision(9);
      for (const PressureRow &row : rows)
        {
          const CaseResult &r = row.result;
          const StudyCase  &c = r.configuration;
          out << c.chamfer_size << ',' << c.back_rake_angle * 180 / M_PI << ','
              << c.groove_levels << ',' << c.confining_pressure << ','
              << r.n_placements << ',' << r.status << ',' << r.mse / 1e6 << ','
              << r.mse_error / 1e6 << ',' << row.anchor_pressure << ','
              << row.factor << ',' << row.bound / 1e6 << ','
              << row.bound_error / 1e6 << ',' << row.ratio << ','
              << row.ratio_error << ',' << states.ucs / 1e6 << ','
              << states.passive_coefficient << '\n';
        }
    }

    void
    print_pressure_table(std::ostream                   &out,
                         const std::vector<PressureRow> &rows,
                         const CorrespondingStates      &states)
    {
      out << "confining pressure: MSE against the corresponding-states lower "
             "bound E(p0) (1 + (K_p - 1) p/UCS)/(1 + (K_p - 1) p0/UCS), UCS "
          << std::setprecision(4) << states.ucs / 1e6
          << " MPa, K_p = " << states.passive_coefficient
          << ", p0 the lowest pressure with an MSE\n"
          << "chamfer  back-rake  level   pressure        MSE      bound  "
             "measured/bound\n";
      for (const PressureRow &row : rows)
        {
          const StudyCase &c = row.result.configuration;
          const double     psi =
            units::parse_quantity("1 psi", units::Quantity::pressure);
          out << std::setprecision(4) << std::setw(5) << c.chamfer_size / 0.0254
              << " in" << std::setw(7) << c.back_rake_angle * 180 / M_PI
              << " deg" << std::setw(7) << c.groove_levels << std::setw(7)
              << c.confining_pressure / psi << " psi" << std::setw(7)
              << row.result.mse / 1e6 << " MPa" << std::setw(7)
              << row.bound / 1e6 << " MPa" << std::setw(10) << row.ratio
              << "\n";
        }
    }

    std::string
    pressure_figure(const std::string              &directory,
                    const std::vector<PressureRow> &rows,
                    const bool                      errors)
    {
      std::vector<postprocess::PressureSeries> series;
      for (unsigned int i = 0; i < rows.size(); ++i)
        {
          const StudyCase &c = rows[i].result.configuration;
          if (i == 0 || !same_group(c, rows[i - 1].result.configuration))
            {
              std::ostringstream title;
              title << std::setprecision(4) << c.chamfer_size / 0.0254
                    << " in, " << c.back_rake_angle * 180 / M_PI
                    << " deg, level " << c.groove_levels;
              series.push_back({title.str(), {}});
            }
          if (rows[i].result.status == "ok")
            series.back().samples.push_back({c.confining_pressure / 1e6,
                                             rows[i].result.mse / 1e6,
                                             rows[i].result.mse_error / 1e6,
                                             rows[i].bound / 1e6});
        }
      return postprocess::write_pressure_figure(directory, series, errors);
    }
  } // namespace study
} // namespace rockcut
