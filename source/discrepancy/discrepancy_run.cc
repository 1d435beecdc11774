#include <rockcut/discrepancy/discrepancy_report.h>
#include <rockcut/discrepancy/discrepancy_run.h>
#include <rockcut/discrepancy/rock_model.h>
#include <rockcut/postprocess/output_directory.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

namespace rockcut
{
  namespace discrepancy
  {
    namespace
    {
      /** The whole text of a file. */
      std::string
      file_text(const std::string &filename)
      {
        std::ifstream      in(filename);
        std::ostringstream s;
        s << in.rdbuf();
        return s.str();
      }

      /** The observation grid of the synthetic tests, blocks unset. */
      std::vector<ObservationInfo>
      observation_grid(const std::vector<TestSpecification> &tests,
                       const SyntheticDataParameters        &p)
      {
        std::vector<ObservationInfo> grid;
        for (const auto &t : tests)
          {
            if (t.kind != TestKind::triaxial)
              continue;
            for (const std::string channel :
                 {"deviatoric_stress", "volumetric_strain"})
              {
                if (channel == "volumetric_strain" && p.volumetric_noise <= 0)
                  continue;
                for (unsigned int j = 1; j <= p.points_per_curve; ++j)
                  {
                    ObservationInfo o;
                    o.test_id = t.id;
                    o.channel = channel;
                    o.x       = p.max_axial_strain * j / p.points_per_curve;
                    o.block   = "pre-peak";
                    grid.push_back(o);
                  }
              }
          }
        for (const auto &t : tests)
          if (t.kind == TestKind::cutting)
            for (const std::string channel : {"cutting_force", "normal_force"})
              {
                ObservationInfo o;
                o.test_id = t.id;
                o.channel = channel;
                o.block   = "steady";
                grid.push_back(o);
              }
        return grid;
      }

      /**
       * The rock model's options for the tests of @p parameters: the
       * material-point and cut settings, and the cut of the prm if a test
       * is a cutting test (with larger base finite-difference steps).
       */
      RockModelOptions
      model_options(const RunParameters                  &parameters,
                    const std::vector<TestSpecification> &tests)
      {
        const auto      &p = parameters.discrepancy;
        RockModelOptions options;
        options.strain_steps          = p.strain_steps;
        options.characteristic_length = p.characteristic_length;
        options.reference_rate        = p.reference_rate;
        options.cutting.realisations  = p.cutting_realisations;
        options.cutting.window_start  = p.cutting_window_start;
        if (std::any_of(tests.begin(), tests.end(), [](const auto &t) {
              return t.kind == TestKind::cutting;
            }))
          {
            options.cutting_setup =
              std::make_shared<const RunParameters>(parameters);
            options.base_step_fraction = 0.02;
          }
        return options;
      }

      /**
       * Blocks from the true deviatoric curve of each test: peak where
       * q >= 0.95 q_max, pre-peak before, post-peak after; a volumetric
       * observation takes the block of the stress at its strain.
       */
      void
      assign_blocks(std::vector<ObservationInfo> &grid,
                    const std::vector<double>    &truth)
      {
        std::map<std::string, double> peak;
        for (unsigned int i = 0; i < grid.size(); ++i)
          if (grid[i].channel == "deviatoric_stress")
            peak[grid[i].test_id] = std::max(peak[grid[i].test_id], truth[i]);
        std::map<std::pair<std::string, double>, std::string> block_at;
        std::map<std::string, bool>                           passed;
        for (unsigned int i = 0; i < grid.size(); ++i)
          if (grid[i].channel == "deviatoric_stress")
            {
              const bool high = truth[i] >= 0.95 * peak[grid[i].test_id];
              if (high)
                passed[grid[i].test_id] = true;
              grid[i].block                          = high ? "peak" :
                                                       passed[grid[i].test_id] ? "post-peak" :
                                                                                 "pre-peak";
              block_at[{grid[i].test_id, grid[i].x}] = grid[i].block;
            }
        for (auto &o : grid)
          if (o.channel == "volumetric_strain")
            o.block = block_at[{o.test_id, o.x}];
      }
    } // namespace

    void
    run_synthetic_data_mode(const RunParameters &parameters,
                            const MPI_Comm       comm)
    {
      const auto &p     = parameters.synthetic;
      const auto  tests = read_tests(p.tests_file, "Synthetic data/Tests file");
      std::vector<ObservationInfo> grid = observation_grid(tests, p);
      std::vector<std::string>     names;
      for (const auto &hidden : p.hidden_effects)
        names.push_back(hidden.first);
      RockModelOptions options     = model_options(parameters, tests);
      options.strain_steps         = p.strain_steps;
      options.cutting.realisations = p.cutting_realisations;
      options.cutting.steps_factor = p.cutting_steps_factor;
      options.cutting.phase        = 0.5;
      const RockModel     truth_model(parameters.material,
                                  {"initial strength"},
                                  names,
                                  tests,
                                  grid,
                                  options,
                                  comm);
      std::vector<double> values;
      for (const auto &m : truth_model.parameters())
        values.push_back(m.start);
      // Each effect has one parameter; its value is given in report units.
      for (unsigned int k = 0; k < p.hidden_effects.size(); ++k)
        values[1 + k] = p.hidden_effects[k].second /
                        truth_model.parameters()[1 + k].unit_factor;
      const std::vector<double> truth = truth_model.predict({values})[0];
      for (const double v : truth)
        if (!std::isfinite(v))
          throw std::runtime_error(
            "a synthetic test did not converge; lower the hidden effects or "
            "raise 'Synthetic data/Strain steps'");
      assign_blocks(grid, truth);
      std::mt19937                     random(p.seed);
      std::normal_distribution<double> noise(0.0, 1.0);
      for (unsigned int i = 0; i < grid.size(); ++i)
        {
          grid[i].sigma =
            grid[i].channel == "deviatoric_stress" ?
              p.stress_noise + p.relative_stress_noise * std::abs(truth[i]) :
            is_cutting_channel(grid[i].channel) ?
              p.force_noise + p.relative_force_noise * std::abs(truth[i]) :
              p.volumetric_noise;
          grid[i].value = truth[i] + grid[i].sigma * noise(random);
        }
      const std::string directory =
        postprocess::prepare_output_directory(parameters.output,
                                              parameters.parameter_file,
                                              comm);
      if (Utilities::MPI::this_mpi_process(comm) != 0)
        return;
      write_tests(directory + "tests.csv", tests);
      write_observations(directory + "observations.csv", grid);
      std::cout << "synthetic data: " << tests.size() << " tests, "
                << grid.size() << " observations, hidden effects:";
      for (const auto &hidden : p.hidden_effects)
        std::cout << " " << hidden.first << " = " << hidden.second;
      if (p.hidden_effects.empty())
        std::cout << " none";
      std::cout << "\nresults in " << directory << std::endl;
    }

    WorkflowResult
    run_discrepancy_mode(const RunParameters &parameters, const MPI_Comm comm)
    {
      const auto  start = std::chrono::steady_clock::now();
      const auto &p     = parameters.discrepancy;
      const auto  tests = read_tests(p.tests_file, "Discrepancy/Tests file");
      const auto  observations =
        read_observations(p.observations_file,
                          tests,
                          "Discrepancy/Observations file");
      const std::string directory =
        postprocess::prepare_output_directory(parameters.output,
                                              parameters.parameter_file,
                                              comm);
      RockModelOptions options = model_options(parameters, tests);
      options.base_key         = file_text(directory + "original.prm");
      if (p.cache)
        {
          options.cache_directory = directory + "cache";
          if (Utilities::MPI::this_mpi_process(comm) == 0)
            std::filesystem::create_directories(options.cache_directory);
          MPI_Barrier(comm);
        }
      const RockModel model(parameters.material,
                            p.base_parameters,
                            p.candidate_effects,
                            tests,
                            observations,
                            options,
                            comm);
      WorkflowOptions workflow;
      workflow.significance        = p.significance;
      workflow.max_rounds          = p.max_rounds;
      workflow.fit_tolerance       = p.fit_tolerance;
      workflow.screen_refit_starts = p.screen_refit_starts;
      const WorkflowResult result  = run_workflow(model, workflow);
      const double         seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        {
          const RunCounts counts{model.n_runs(),
                                 model.n_cache_hits(),
                                 Utilities::MPI::n_mpi_processes(comm),
                                 seconds};
          write_report(directory, model, result, counts);
          write_json(directory, model, result, counts);
          const std::string failure = write_plots(directory, model, result);
          if (!failure.empty() && !parameters.output.test_output)
            std::cout << "plots not made: " << failure << "\n";
          std::cout << "named effects:";
          for (const auto &e : result.named_effects)
            std::cout << " '" << e << "'";
          if (result.named_effects.empty())
            std::cout << " none";
          if (!result.tentative_effects.empty())
            {
              std::cout << "\ntentative (the misfit stays outside the noise "
                           "band):";
              for (const auto &e : result.tentative_effects)
                std::cout << " '" << e << "'";
            }
          std::cout << "\nverdict: " << result.verdict << "\nresults in "
                    << directory << std::endl;
        }
      return result;
    }
  } // namespace discrepancy
} // namespace rockcut
