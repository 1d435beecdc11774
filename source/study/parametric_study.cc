#include <rockcut/parameters/input_error.h>
#include <rockcut/parameters/units.h>
#include <rockcut/postprocess/output_directory.h>
#include <rockcut/postprocess/study_figures.h>
#include <rockcut/solver/simulator.h>
#include <rockcut/study/mass_scaling_convergence.h>
#include <rockcut/study/objectivity.h>
#include <rockcut/study/parametric_study.h>
#include <rockcut/study/pressure_study.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <tuple>

namespace rockcut
{
  namespace study
  {
    namespace
    {
      std::string
      case_name(const unsigned int index)
      {
        std::ostringstream s;
        s << "case_" << std::setw(2) << std::setfill('0') << index;
        return s.str();
      }

      /** The directory name of placement @p k of case @p index. */
      std::string
      run_name(const unsigned int index,
               const unsigned int k,
               const unsigned int n_placements)
      {
        return n_placements == 1 ? case_name(index) :
                                   case_name(index) + "_p" + std::to_string(k);
      }

      /**
       * The damping's work over the cutter work from an explicit run's
       * @p metrics (NaN without them).
       */
      double
      damping_share(const std::vector<std::pair<std::string, double>> &metrics)
      {
        double damping = std::numeric_limits<double>::quiet_NaN(),
               work    = damping;
        for (const auto &[key, value] : metrics)
          if (key == "damping_energy_J")
            damping = value;
          else if (key == "cutter_work_J")
            work = value;
        return work > 0 ? damping / work :
                          std::numeric_limits<double>::quiet_NaN();
      }

      /** Run one case on @p comm; the window samples go to a CSV. */
      CaseResult
      run_case(const RunParameters &p, const StudyCase &c, const MPI_Comm comm)
      {
        CaseResult r;
        r.configuration    = c;
        const double start = MPI_Wtime();
        try
          {
            const solver::RunResult result = solver::run_simulation(p, comm);
            const auto             &w      = result.window;
            r.mse                          = w.mse;
            r.mse_nominal                  = w.mse_nominal;
            r.cutting_force                = w.cutting_force;
            r.normal_force                 = w.normal_force;
            r.aggressiveness               = w.aggressiveness;
            r.force_angle_deg              = w.force_angle_deg;
            r.n_dofs                       = result.n_dofs;
            r.damping_share                = damping_share(result.metrics);
            for (const auto &check : result.checks)
              if (!check.passed)
                r.status = "self-check failed";
            if (Utilities::MPI::this_mpi_process(comm) == 0)
              {
                std::ofstream out(p.output.directory + "/window_samples.csv");
                out << "cut_distance_m,Fc_N,Fn_N\n";
                for (const auto &s : result.steps)
                  if (s.cut_distance >= w.start - 1e-12 &&
                      s.cut_distance <= w.end + 1e-12)
                    out << s.cut_distance << ',' << s.cutting_force << ','
                        << s.normal_force << '\n';
              }
          }
        catch (const solver::NonConvergence &)
          {
            r.status = "not converged";
          }
        r.wall_time = Utilities::MPI::max(MPI_Wtime() - start, comm);
        return r;
      }

      /** Numbers of a result, for the reduction over ranks. */
      constexpr unsigned int n_values = 10;

      void
      pack(const CaseResult &r, double *v)
      {
        const double status           = r.status == "ok"            ? 1 :
                                        r.status == "not converged" ? 2 :
                                                                      3;
        const double values[n_values] = {r.mse,
                                         r.mse_nominal,
                                         r.cutting_force,
                                         r.normal_force,
                                         r.aggressiveness,
                                         r.force_angle_deg,
                                         r.wall_time,
                                         status,
                                         r.n_dofs,
                                         r.damping_share};
        std::copy(values, values + n_values, v);
      }

      CaseResult
      unpack(const StudyCase &c, const double *v)
      {
        CaseResult r;
        r.configuration   = c;
        r.mse             = v[0];
        r.mse_nominal     = v[1];
        r.cutting_force   = v[2];
        r.normal_force    = v[3];
        r.aggressiveness  = v[4];
        r.force_angle_deg = v[5];
        r.wall_time       = v[6];
        r.status          = v[7] == 1 ? "ok" :
                            v[7] == 2 ? "not converged" :
                                        "self-check failed";
        r.n_dofs          = v[8];
        r.damping_share   = v[9];
        return r;
      }

      /** Mean of @p values and the standard error of that mean. */
      std::pair<double, double>
      mean_and_error(const std::vector<double> &values)
      {
        const double n    = values.size();
        double       mean = 0, squares = 0;
        for (const double v : values)
          mean += v / n;
        for (const double v : values)
          squares += (v - mean) * (v - mean);
        return {mean, n > 1 ? std::sqrt(squares / (n - 1) / n) : 0.0};
      }

      /**
       * A case's result from those of its placements: the means of the MSE,
       * nominal MSE, Fc and Fn over the placements that converged and passed
       * their self-checks (an MSE only where it is finite: a short cut may
       * remove nothing in its window), the standard errors of the MSE, Fc
       * and Fn (not a number where, of several placements, only one value is
       * usable), the aggressiveness and force angle of the mean forces, the
       * summed wall time, the mean damping share, and the first failure as
       * the status.
       */
      CaseResult
      combine_placements(const StudyCase               &c,
                         const std::vector<CaseResult> &runs)
      {
        CaseResult r;
        r.configuration = c;
        r.n_placements  = runs.size();
        std::vector<double> mse, mse_nominal, fc, fn, damping;
        unsigned int        n_with_dofs = 0;
        for (const auto &run : runs)
          if (run.n_dofs > 0)
            {
              r.n_dofs += run.n_dofs;
              ++n_with_dofs;
            }
        // A run that did not converge reports no dofs.
        r.n_dofs /= std::max(n_with_dofs, 1u);
        for (const auto &run : runs)
          {
            r.wall_time += run.wall_time;
            if (run.status != "ok")
              {
                if (r.status == "ok")
                  r.status = run.status;
                continue;
              }
            if (std::isfinite(run.mse))
              mse.push_back(run.mse);
            if (std::isfinite(run.mse_nominal))
              mse_nominal.push_back(run.mse_nominal);
            fc.push_back(run.cutting_force);
            fn.push_back(run.normal_force);
            damping.push_back(run.damping_share);
          }
        const double nan = std::numeric_limits<double>::quiet_NaN();
        if (!damping.empty())
          r.damping_share = mean_and_error(damping).first;
        r.mse = r.mse_error = r.mse_nominal = nan;
        if (!mse.empty())
          std::tie(r.mse, r.mse_error) = mean_and_error(mse);
        if (!mse_nominal.empty())
          r.mse_nominal = mean_and_error(mse_nominal).first;
        if (fc.empty())
          return r;
        std::tie(r.cutting_force, r.cutting_force_error) = mean_and_error(fc);
        std::tie(r.normal_force, r.normal_force_error)   = mean_and_error(fn);
        // Of several placements, one usable value has no error to report
        // (not an error of 0).
        if (runs.size() > 1 && mse.size() < 2)
          r.mse_error = nan;
        if (runs.size() > 1 && fc.size() < 2)
          r.cutting_force_error = r.normal_force_error = nan;
        // As postprocess::SteadyWindow: 0 where the mean normal force is 0.
        r.aggressiveness =
          r.normal_force != 0 ? r.cutting_force / r.normal_force : 0;
        r.force_angle_deg =
          std::atan2(r.normal_force, r.cutting_force) * 180 / M_PI;
        return r;
      }

      /** One result's columns from mse_MPa to wall_time_s and status. */
      void
      write_metrics(std::ostream &out, const CaseResult &r)
      {
        out << r.mse / 1e6 << ',' << r.mse_nominal / 1e6 << ','
            << r.cutting_force << ',' << r.normal_force << ','
            << r.aggressiveness << ',' << r.force_angle_deg << ','
            << r.wall_time << ',' << r.status;
      }

      void
      write_study_csv(const std::string             &filename,
                      const std::vector<CaseResult> &results)
      {
        std::ofstream out(filename);
        out << "case,chamfer_size_m,back_rake_deg,mse_MPa,mse_nominal_MPa,"
               "cutting_force_N,normal_force_N,aggressiveness,"
               "force_angle_deg,wall_time_s,status,placements,"
               "mse_error_MPa,cutting_force_error_N,normal_force_error_N,"
               "groove_levels,dofs,confining_pressure_Pa,"
               "mass_scaling_factor,damping_share\n"
            << std::setprecision(9);
        for (unsigned int i = 0; i < results.size(); ++i)
          {
            const auto &r = results[i];
            out << case_name(i) << ',' << r.configuration.chamfer_size << ','
                << r.configuration.back_rake_angle * 180 / M_PI << ',';
            write_metrics(out, r);
            out << ',' << r.n_placements << ',' << r.mse_error / 1e6 << ','
                << r.cutting_force_error << ',' << r.normal_force_error << ','
                << r.configuration.groove_levels << ',' << r.n_dofs << ','
                << r.configuration.confining_pressure << ','
                << r.configuration.mass_scaling_factor << ',' << r.damping_share
                << '\n';
          }
      }

      /** Every placement's result, with the depth of its mesh line. */
      void
      write_placements_csv(const std::string             &filename,
                           const std::vector<CaseResult> &runs,
                           const std::vector<double>     &line_depths,
                           const unsigned int             n_placements)
      {
        std::ofstream out(filename);
        out << "run,case,placement,mesh_line_depth_m,mse_MPa,mse_nominal_MPa,"
               "cutting_force_N,normal_force_N,aggressiveness,"
               "force_angle_deg,wall_time_s,status,groove_levels,dofs,"
               "confining_pressure_Pa,mass_scaling_factor,damping_share\n"
            << std::setprecision(9);
        for (unsigned int j = 0; j < runs.size(); ++j)
          {
            out << run_name(j / n_placements, j % n_placements, n_placements)
                << ',' << case_name(j / n_placements) << ',' << j % n_placements
                << ',' << line_depths[j] << ',';
            write_metrics(out, runs[j]);
            out << ',' << runs[j].configuration.groove_levels << ','
                << runs[j].n_dofs << ','
                << runs[j].configuration.confining_pressure << ','
                << runs[j].configuration.mass_scaling_factor << ','
                << runs[j].damping_share << '\n';
          }
      }

      void
      print_table(const RunParameters           &parameters,
                  const std::vector<CaseResult> &results)
      {
        const bool         test = parameters.output.test_output;
        const unsigned int n    = parameters.study.mesh_placements;
        std::cout << "parametric study: " << results.size() << " cases";
        if (n > 1)
          std::cout << ", each the mean of " << n
                    << " mesh placements (+- its standard error)";
        const bool   levels    = !parameters.study.groove_levels.empty();
        const bool   pressures = !parameters.study.confining_pressures.empty();
        const bool   factors   = !parameters.study.mass_scaling_factors.empty();
        const double psi =
          units::parse_quantity("1 psi", units::Quantity::pressure);
        std::cout << "\ncase     chamfer  back-rake"
                  << (levels ? "  level" : "")
                  << (pressures ? "   pressure" : "")
                  << (factors ? "  multiple  damping" : "")
                  << "      MSE  nominal MSE"
                     "       Fc       Fn  Fc/Fn  angle"
                  << (test ? "" : "  wall time") << "  status\n";
        for (unsigned int i = 0; i < results.size(); ++i)
          {
            const auto &r     = results[i];
            const auto  error = [&](const double e) {
              std::ostringstream s;
              if (n > 1)
                s << " +- " << std::setprecision(2) << e;
              return s.str();
            };
            std::cout << std::left << std::setw(8) << case_name(i) << std::right
                      << std::setprecision(4) << std::setw(7)
                      << r.configuration.chamfer_size / 0.0254 << " in"
                      << std::setw(7)
                      << r.configuration.back_rake_angle * 180 / M_PI << " deg";
            if (levels)
              std::cout << std::setw(7) << r.configuration.groove_levels;
            if (pressures)
              std::cout << std::setw(7)
                        << r.configuration.confining_pressure / psi << " psi";
            if (factors)
              std::cout << std::setw(10) << r.configuration.mass_scaling_factor
                        << std::setw(9) << std::setprecision(2)
                        << r.damping_share << std::setprecision(4);
            std::cout << std::setw(7) << r.mse / 1e6 << error(r.mse_error / 1e6)
                      << " MPa" << std::setw(9) << r.mse_nominal / 1e6 << " MPa"
                      << std::setw(7) << r.cutting_force
                      << error(r.cutting_force_error) << " N" << std::setw(7)
                      << r.normal_force << error(r.normal_force_error) << " N"
                      << std::setw(7) << r.aggressiveness << std::setw(7)
                      << r.force_angle_deg;
            if (!test)
              std::cout << std::setw(9) << r.wall_time << " s";
            std::cout << "  " << r.status << "\n";
          }
        if (test)
          {
            bool all_ok = true;
            for (const auto &r : results)
              all_ok = all_ok && r.status == "ok";
            std::cout << "check every case converged and passed its "
                         "self-checks: "
                      << (all_ok ? "OK" : "FAIL") << "\n";
          }
      }

      /**
       * The test line that every geometry was compared from each @p what
       * (level, multiple) to the next: @p n_compared pairs of @p n_results
       * cases, @p n of each geometry in a row.
       */
      void
      print_all_compared(const std::string &what,
                         const std::size_t  n_compared,
                         const std::size_t  n_results,
                         const std::size_t  n)
      {
        std::cout << "check every geometry is compared from each " << what
                  << " to the next: "
                  << (n_compared == n_results / n * (n - 1) ? "OK" : "FAIL")
                  << "\n";
      }

      /**
       * objectivity.csv and the objectivity table of a study over several
       * groove levels; with test output, whether every geometry was
       * compared from each level to the next (a case that failed leaves its
       * pairs out).
       */
      void
      report_objectivity(const RunParameters           &parameters,
                         const std::vector<CaseResult> &results,
                         const std::string             &directory)
      {
        const double tolerance   = parameters.study.objectivity_tolerance;
        const auto   comparisons = compare_levels(results, tolerance);
        write_objectivity_csv(directory + "objectivity.csv", comparisons);
        print_objectivity(std::cout,
                          comparisons,
                          tolerance,
                          parameters.output.test_output);
        if (parameters.output.test_output)
          print_all_compared("level",
                             comparisons.size(),
                             results.size(),
                             parameters.study.groove_levels.size());
      }

      /**
       * mass_scaling.csv and the mass-scaling table of a study over several
       * multiples; with test output, whether every geometry was compared
       * from each multiple to the next.
       */
      void
      report_mass_scaling(const RunParameters           &parameters,
                          const std::vector<CaseResult> &results,
                          const std::string             &directory)
      {
        const double tolerance   = parameters.study.objectivity_tolerance;
        const auto   comparisons = compare_mass_scaling(results, tolerance);
        write_mass_scaling_csv(directory + "mass_scaling.csv", comparisons);
        print_mass_scaling(std::cout,
                           comparisons,
                           tolerance,
                           parameters.output.test_output);
        if (parameters.output.test_output)
          print_all_compared("multiple",
                             comparisons.size(),
                             results.size(),
                             parameters.study.mass_scaling_factors.size());
      }

      /**
       * pressure.csv, the pressure table and figure_pressure of a study over
       * several confining pressures.
       */
      void
      report_pressures(const RunParameters           &parameters,
                       const std::vector<CaseResult> &results,
                       const std::string             &directory)
      {
        const auto states =
          CorrespondingStates::from_material(parameters.material);
        const auto rows = pressure_rows(results, states);
        write_pressure_csv(directory + "pressure.csv", rows, states);
        print_pressure_table(std::cout, rows, states);
        const std::string figure =
          pressure_figure(directory,
                          rows,
                          parameters.study.mesh_placements > 1);
        if (!figure.empty() && !parameters.output.test_output)
          std::cout << "figure not made: " << figure << "\n";
      }
    } // namespace

    RunParameters
    case_parameters(const RunParameters &base,
                    const StudyCase     &c,
                    const unsigned int   k,
                    const unsigned int   n_placements,
                    const std::string   &directory)
    {
      RunParameters p          = base;
      p.simulation_type        = SimulationType::cutting;
      p.cutter.chamfer_size    = c.chamfer_size;
      p.cutter.back_rake_angle = c.back_rake_angle;
      // The geostatic initial stress, BoundaryParameters::initial_stress(),
      // follows the pressure.
      p.boundary.confining_pressure = c.confining_pressure;
      p.output.directory            = directory;
      p.output.keep_previous        = false;
      p.output.screen               = false;
      const int extra =
        int(c.groove_levels) - int(base.refinement.groove_levels);
      p.refinement.groove_levels = c.groove_levels;
      if (c.mass_scaling_factor > 0)
        {
          p.explicit_solver.target_time_step        = 0;
          p.explicit_solver.target_time_step_factor = c.mass_scaling_factor;
        }
      if (base.study.scale_cut_steps)
        p.loading.cut_steps = std::max<unsigned int>(
          1, std::lround(base.loading.cut_steps * std::pow(2.0, extra)));
      if (n_placements > 1)
        {
          const double groove_cell =
            geometry::groove_cell_size(p.sample, p.refinement);
          p.sample.mesh_line_depth =
            p.cutter.depth_of_cut + groove_cell * k / n_placements;
        }
      return p;
    }

    std::vector<CaseResult>
    run_parametric_study(const RunParameters &parameters, const MPI_Comm comm)
    {
      const std::vector<StudyCase> cases = parameters.study.cases(
        parameters.refinement.groove_levels,
        parameters.boundary.confining_pressure,
        parameters.explicit_solver.target_time_step_factor);
      const unsigned int n_ranks  = Utilities::MPI::n_mpi_processes(comm);
      const unsigned int rank     = Utilities::MPI::this_mpi_process(comm);
      const unsigned int per_case = parameters.study.ranks_per_case == 0 ?
                                      n_ranks :
                                      parameters.study.ranks_per_case;
      require(parameters.study.mesh_placements == 1 ||
                parameters.sample.source == geometry::MeshSource::block,
              "Parametric study/Mesh placements",
              "mesh placements shift the block mesh; with 'Rock sample/Mesh "
              "source = gmsh' use 1");
      require(n_ranks % per_case == 0,
              "Parametric study/Ranks per case",
              std::to_string(per_case) + " does not divide the " +
                std::to_string(n_ranks) +
                " ranks; choose a divisor or 0 (all ranks per case)");
      const std::string directory =
        postprocess::prepare_output_directory(parameters.output,
                                              parameters.parameter_file,
                                              comm);

      // Groups of per_case ranks; group g runs cases g, g + n_groups, ...
      const unsigned int n_groups = n_ranks / per_case;
      const unsigned int group    = rank / per_case;
      MPI_Comm           group_comm;
      MPI_Comm_split(comm, group, rank, &group_comm);
      const bool group_root = Utilities::MPI::this_mpi_process(group_comm) == 0;

      // Run j is placement j % N of case j / N.
      const unsigned int  n_placements = parameters.study.mesh_placements;
      const unsigned int  n_runs       = cases.size() * n_placements;
      std::vector<double> values(n_runs * n_values, 0.0);
      std::vector<double> line_depths(n_runs);
      for (unsigned int j = 0; j < n_runs; ++j)
        {
          const unsigned int  i = j / n_placements, k = j % n_placements;
          const RunParameters p =
            case_parameters(parameters,
                            cases[i],
                            k,
                            n_placements,
                            directory + run_name(i, k, n_placements));
          line_depths[j] = p.sample.mesh_line_depth;
          if (j % n_groups != group)
            continue;
          const CaseResult r = run_case(p, cases[i], group_comm);
          if (group_root)
            pack(r, &values[j * n_values]);
        }
      MPI_Comm_free(&group_comm);
      MPI_Allreduce(
        MPI_IN_PLACE, values.data(), values.size(), MPI_DOUBLE, MPI_SUM, comm);

      std::vector<CaseResult> runs, results;
      for (unsigned int j = 0; j < n_runs; ++j)
        runs.push_back(unpack(cases[j / n_placements], &values[j * n_values]));
      for (unsigned int i = 0; i < cases.size(); ++i)
        results.push_back(combine_placements(
          cases[i],
          std::vector<CaseResult>(runs.begin() + i * n_placements,
                                  runs.begin() + (i + 1) * n_placements)));
      if (rank == 0 && n_placements > 1)
        write_placements_csv(directory + "placements.csv",
                             runs,
                             line_depths,
                             n_placements);
      if (rank == 0)
        {
          write_study_csv(directory + "study.csv", results);
          print_table(parameters, results);
          if (parameters.study.groove_levels.size() > 1)
            report_objectivity(parameters, results, directory);
          if (parameters.study.mass_scaling_factors.size() > 1)
            report_mass_scaling(parameters, results, directory);
          if (parameters.study.confining_pressures.size() > 1)
            report_pressures(parameters, results, directory);
          std::vector<postprocess::StudyPoint> points;
          for (unsigned int i = 0; i < cases.size(); ++i)
            if (results[i].status == "ok")
              // The Fn-Fc figure plots the window samples of placement 0.
              points.push_back({run_name(i, 0, n_placements),
                                cases[i].chamfer_size,
                                cases[i].back_rake_angle * 180 / M_PI,
                                results[i].mse / 1e6,
                                results[i].mse_nominal / 1e6,
                                results[i].cutting_force,
                                results[i].normal_force,
                                cases[i].confining_pressure});
          const std::string figures =
            postprocess::write_study_figures(directory, points);
          if (!figures.empty() && !parameters.output.test_output)
            std::cout << "figures not made: " << figures << "\n";
          std::cout << "results in " << directory << std::endl;
        }
      return results;
    }
  } // namespace study
} // namespace rockcut
