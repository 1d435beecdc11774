#include <rockcut/explicit/explicit_report.h>
#include <rockcut/parameters/units.h>
#include <rockcut/postprocess/run_report.h>

#include <cmath>
#include <iomanip>
#include <limits>

namespace rockcut
{
  namespace explicit_dynamics
  {
    using postprocess::rounded;
    using units::format_quantity;
    using units::Quantity;

    template <int dim>
    void
    print_explicit_header(ConditionalOStream          &out,
                          const RunParameters         &p,
                          const ExplicitDynamics<dim> &dynamics,
                          const ObstacleMotion<dim>   &motion)
    {
      const ExplicitParameters &e    = p.explicit_solver;
      const MassScalingReport   mass = dynamics.mass_scaling();
      const double steps             = motion.end_time() / dynamics.time_step();
      out << "explicit: time step " << rounded(dynamics.time_step())
          << " s (safety " << rounded(e.safety_factor)
          << " x smallest cell limit " << rounded(dynamics.stable_time_step())
          << " s";
      if (mass.target_time_step > 0)
        out << ", mass scaling target " << rounded(mass.target_time_step)
            << " s";
      out << "), speed "
          << format_quantity(p.loading.cutter_speed, Quantity::velocity)
          << ", duration " << rounded(motion.end_time()) << " s";
      if (!p.output.test_output)
        out << ", about " << std::lround(steps) << " steps";
      out << std::endl;
      if (mass.target_time_step > 0)
        {
          const auto box = mass.region.get_boundary_points();
          out << "mass scaling: " << rounded(mass.added_percent())
              << " % of the mass added to " << mass.scaled_cells
              << " cells (largest factor " << rounded(mass.largest_factor)
              << ")";
          if (mass.scaled_cells > 0)
            out << " in x " << rounded(box.first[0] * 1e3) << " to "
                << rounded(box.second[0] * 1e3) << " mm, y "
                << rounded(box.first[1] * 1e3) << " to "
                << rounded(box.second[1] * 1e3) << " mm";
          out << std::endl;
        }
    }

    void
    print_explicit_record(ConditionalOStream            &out,
                          const RunParameters           &p,
                          const postprocess::StepRecord &r,
                          const ExplicitRecord          &x)
    {
      if (p.output.test_output)
        return;
      const double internal = x.energy.internal();
      out << "record " << std::setw(5) << r.step << "  t " << std::setw(10)
          << std::setprecision(4) << x.time << " s  steps " << std::setw(8)
          << x.steps << "  x " << std::fixed << std::setprecision(4)
          << r.cutter_x * 1e3 << " mm  depth " << r.depth * 1e3 << " mm"
          << std::defaultfloat << "  Fc " << std::setprecision(5)
          << r.cutting_force << " N  Fn " << r.normal_force << " N  contact "
          << r.active_set_size << "  KE/IE " << std::setprecision(3)
          << (internal != 0 ? x.energy.kinetic / internal : 0.0) << "  balance "
          << x.energy.error();
      if (p.explicit_solver.crushed_particles)
        out << "  particles " << x.particles;
      out << std::endl;
    }

    namespace
    {
      /** The indices of the records inside the steady window. */
      std::vector<unsigned int>
      window_records(const solver::RunResult &result)
      {
        std::vector<unsigned int> indices;
        const auto               &w = result.window;
        for (unsigned int k = 0; k < result.steps.size(); ++k)
          {
            const auto &s = result.steps[k];
            if (s.time > 1 && s.cut_distance >= w.start - 1e-12 &&
                s.cut_distance <= w.end + 1e-12)
              indices.push_back(k);
          }
        // Without a cut phase the window is the last record, as in
        // postprocess::steady_window().
        if (indices.empty() && !result.steps.empty())
          indices.push_back(result.steps.size() - 1);
        return indices;
      }

      /** The window's figures: kinetic ratio, balance error, duty. */
      struct WindowFigures
      {
        double kinetic_ratio = 0, balance_error = 0, contact_duty = 0;
      };

      WindowFigures
      window_figures(const solver::RunResult           &result,
                     const std::vector<ExplicitRecord> &records)
      {
        WindowFigures f;
        unsigned int  steps = 0, contact = 0;
        for (const unsigned int k : window_records(result))
          {
            const EnergyBalance &e = records[k].energy;
            f.kinetic_ratio =
              std::max(f.kinetic_ratio,
                       std::abs(e.kinetic) /
                         std::max(std::abs(e.internal()), 1e-300));
            if (std::isfinite(e.error()))
              f.balance_error = std::max(f.balance_error, e.error());
            steps += records[k].interval_steps;
            contact += records[k].contact_steps;
          }
        f.contact_duty = steps > 0 ? double(contact) / steps : 0;
        return f;
      }

      /**
       * The steady window's force by cutter part (means over the cut
       * distance by the trapezoidal rule, as the cut's forces are):
       * each part's cutting and normal force, its share of the cutting
       * force, and the face's and the chamfer's interface angles
       * (interface_angle()) next to the friction angle atan(mu).
       */
      void
      add_part_metrics(const RunParameters               &p,
                       const std::vector<ExplicitRecord> &records,
                       solver::RunResult                 &result)
      {
        if (records.back().parts.empty())
          return;
        std::vector<PartForce>          mean(n_cutter_parts);
        double                          length   = 0;
        const std::vector<unsigned int> window   = window_records(result);
        const auto                      distance = [&](const unsigned int m) {
          return result.steps[window[m]].cut_distance;
        };
        for (unsigned int j = 0; j < window.size(); ++j)
          {
            // The record's share of the window's length.
            const double w =
              window.size() == 1 ?
                1.0 :
                0.5 *
                  (distance(std::min<unsigned int>(j + 1, window.size() - 1)) -
                   distance(j > 0 ? j - 1 : 0));
            length += w;
            for (unsigned int i = 0; i < n_cutter_parts; ++i)
              {
                const PartForce &f = records[window[j]].parts[i];
                mean[i].cutting += w * f.cutting;
                mean[i].normal += w * f.normal;
                mean[i].pressing += w * f.pressing;
                mean[i].sliding += w * f.sliding;
              }
          }
        double total = 0;
        for (const PartForce &f : mean)
          total += f.cutting;
        for (unsigned int i = 0; i < n_cutter_parts; ++i)
          {
            const std::string name = "cutter_" + cutter_part_name(i);
            const double      s    = length > 0 ? 1 / length : 0;
            result.metrics.emplace_back(name + "_cutting_force_N",
                                        s * mean[i].cutting);
            result.metrics.emplace_back(name + "_normal_force_N",
                                        s * mean[i].normal);
            result.metrics.emplace_back(name + "_cutting_share",
                                        total != 0 ? mean[i].cutting / total :
                                                     0.0);
            if (i < 2 && (i == 0 || p.cutter.chamfer_size > 0))
              result.metrics.emplace_back(name + "_interface_angle_deg",
                                          std::atan2(mean[i].sliding,
                                                     mean[i].pressing) *
                                            180 / M_PI);
          }
        result.metrics.emplace_back("interface_friction_angle_deg",
                                    std::atan(p.contact.friction_coefficient) *
                                      180 / M_PI);
      }
    } // namespace

    void
    add_explicit_results(const RunParameters               &p,
                         const std::vector<ExplicitRecord> &records,
                         const MassScalingReport           &mass,
                         solver::RunResult                 &result)
    {
      if (records.empty())
        return;
      const WindowFigures  window        = window_figures(result, records);
      const EnergyBalance &e             = records.back().energy;
      double               smallest_step = std::numeric_limits<double>::max();
      double               corner_depth  = 0;
      unsigned int         buried        = 0;
      unsigned int         particles_max = 0, through = 0;
      for (const ExplicitRecord &r : records)
        {
          particles_max = std::max(particles_max, r.particles);
          through       = std::max(through, r.particles_through_faces);
          smallest_step = std::min(smallest_step, r.time_step);
          corner_depth  = std::max(corner_depth, r.corner_depth);
          buried += r.buried_corner_steps;
        }
      result.metrics = {{"energy_balance_error", e.error()},
                        {"energy_balance_error_window_max",
                         window.balance_error},
                        {"kinetic_to_internal_ratio", window.kinetic_ratio},
                        {"contact_duty", window.contact_duty},
                        {"cutter_work_J", e.cutter_work},
                        {"pressure_work_J", e.pressure_work},
                        {"mass_scaling_work_J", e.mass_scaling_work},
                        {"kinetic_energy_J", e.kinetic},
                        {"internal_energy_J", e.internal()},
                        {"elastic_energy_J", e.elastic},
                        {"viscous_energy_J", e.viscous},
                        {"damping_energy_J", e.damping},
                        {"damping_drift_energy_J", e.damping_drift},
                        {"friction_energy_J", e.friction},
                        {"contact_spring_energy_J", e.contact_springs},
                        {"removed_energy_J", e.removed()},
                        {"explicit_time_steps", double(records.back().steps)},
                        {"final_time_s", records.back().time},
                        {"time_step_first_s", records.front().time_step},
                        {"time_step_smallest_s", smallest_step},
                        {"cutter_speed_m_per_s", p.loading.cutter_speed},
                        {"mass_scaling_target_s", mass.target_time_step},
                        {"added_mass_percent", mass.added_percent()},
                        {"mass_scaled_cells", double(mass.scaled_cells)},
                        {"mass_scaling_largest_factor", mass.largest_factor},
                        {"corner_depth_max_m", corner_depth},
                        {"buried_corner_steps", double(buried)}};
      if (p.explicit_solver.crushed_particles)
        {
          result.metrics.emplace_back("crushed_particles_created",
                                      double(records.back().particles_created));
          result.metrics.emplace_back("crushed_particles_alive_max",
                                      double(particles_max));
          result.metrics.emplace_back("particle_face_crossings_max",
                                      double(through));
          result.metrics.emplace_back("crushed_particles_area_fraction",
                                      records.back().particles_area_fraction);
        }
      add_part_metrics(p, records, result);
      result.checks.push_back(
        {"quasi-static: kinetic / internal energy over the steady window",
         window.kinetic_ratio,
         0.05,
         window.kinetic_ratio <= 0.05});
      if (std::abs(e.external()) > 0)
        result.checks.push_back(
          {"energy balance closes (imbalance / external work)",
           e.error(),
           0.02,
           e.error() <= 0.02});
    }

    template <int dim>
    void
    add_removal_metrics(const solver::Erosion<dim> &erosion,
                        solver::RunResult          &result)
    {
      using solver::RemovalCause;
      const std::vector<std::pair<std::string, RemovalCause>> causes = {
        {"removed_by_cracks", RemovalCause::crack},
        {"removed_by_distortion_limit", RemovalCause::strain_limit},
        {"removed_by_shape_limits", RemovalCause::shape_limit}};
      for (const auto &cause : causes)
        {
          const solver::RemovalTally &tally = erosion.removals(cause.second);
          result.metrics.emplace_back(cause.first + "_cells",
                                      double(tally.cells));
          if (tally.cells > 0)
            result.metrics.emplace_back(cause.first + "_mean_pressure_MPa",
                                        tally.mean_pressure() / 1e6);
        }
    }

    double
    metric(const solver::RunResult &result, const std::string &key)
    {
      for (const auto &m : result.metrics)
        if (m.first == key)
          return m.second;
      return std::numeric_limits<double>::quiet_NaN();
    }

    void
    print_explicit_results(ConditionalOStream      &out,
                           const RunParameters     &p,
                           const solver::RunResult &result)
    {
      if (result.metrics.empty())
        return;
      out << "energy balance error "
          << rounded(metric(result, "energy_balance_error")) << " (window max "
          << rounded(metric(result, "energy_balance_error_window_max"))
          << "), kinetic/internal "
          << rounded(metric(result, "kinetic_to_internal_ratio"))
          << ", contact duty " << rounded(metric(result, "contact_duty"))
          << std::endl;
      if (!p.output.test_output)
        out << metric(result, "explicit_time_steps") << " time steps, "
            << "smallest " << metric(result, "time_step_smallest_s")
            << " s, added mass " << metric(result, "added_mass_percent") << " %"
            << std::endl;
      if (!p.output.test_output &&
          std::isfinite(metric(result, "cutter_face_cutting_share")))
        {
          out << "cutter parts (share of Fc, interface angle):";
          for (unsigned int i = 0; i < n_cutter_parts; ++i)
            {
              const std::string name = "cutter_" + cutter_part_name(i);
              out << (i > 0 ? "," : "") << " " << cutter_part_name(i) << " "
                  << rounded(100 * metric(result, name + "_cutting_share"))
                  << " %";
              const double angle =
                metric(result, name + "_interface_angle_deg");
              if (std::isfinite(angle))
                out << " " << rounded(angle) << " deg";
            }
          out << "; friction angle "
              << rounded(metric(result, "interface_friction_angle_deg"))
              << " deg" << std::endl;
        }
    }

    template void
    print_explicit_header<2>(ConditionalOStream &,
                             const RunParameters &,
                             const ExplicitDynamics<2> &,
                             const ObstacleMotion<2> &);
    template void
    print_explicit_header<3>(ConditionalOStream &,
                             const RunParameters &,
                             const ExplicitDynamics<3> &,
                             const ObstacleMotion<3> &);
    template void
    add_removal_metrics(const solver::Erosion<2> &, solver::RunResult &);
    template void
    add_removal_metrics(const solver::Erosion<3> &, solver::RunResult &);
  } // namespace explicit_dynamics
} // namespace rockcut
