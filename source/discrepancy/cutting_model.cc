#include <rockcut/discrepancy/cutting_model.h>
#include <rockcut/solver/simulator.h>

#include <cmath>

namespace rockcut
{
  namespace discrepancy
  {
    namespace
    {
      /** The run of one realisation of a cutting test. */
      RunParameters
      realisation_parameters(const RunParameters       &setup,
                             const TestSpecification   &test,
                             const ModelConfiguration  &c,
                             const double               rate_factor,
                             const CuttingModelOptions &options,
                             const unsigned int         k)
      {
        RunParameters p   = setup;
        p.simulation_type = SimulationType::cutting;
        p.material        = c.material;
        for (auto &point : p.material.hardening.table)
          point.second *= rate_factor;
        p.contact.friction_coefficient += c.interface_friction;
        p.cutter.build_up_thickness += c.build_up_thickness;
        if (std::isfinite(test.back_rake))
          p.cutter.back_rake_angle = test.back_rake;
        if (std::isfinite(test.chamfer))
          p.cutter.chamfer_size = test.chamfer;
        if (std::isfinite(test.depth_of_cut))
          p.cutter.depth_of_cut = test.depth_of_cut;
        p.boundary.confining_pressure = test.confinement;
        p.loading.cut_steps *= options.steps_factor;
        const double groove_cell =
          p.sample.coarse_cell_size / std::pow(2.0, p.refinement.groove_levels);
        p.cutter.initial_position -=
          groove_cell * (k + options.phase) / options.realisations;
        p.output.steady_window_start = options.window_start;
        p.output.screen              = false;
        p.output.test_output         = true;
        p.refinement.n_cycles        = 1;
        return p;
      }
    } // namespace

    CuttingPrediction
    run_cutting_test(const RunParameters       &setup,
                     const TestSpecification   &test,
                     const ModelConfiguration  &c,
                     const double               rate_factor,
                     const CuttingModelOptions &options)
    {
      std::vector<double> fc, fn;
      for (unsigned int k = 0; k < options.realisations; ++k)
        {
          const RunParameters p =
            realisation_parameters(setup, test, c, rate_factor, options, k);
          const solver::RunResult r =
            solver::run_simulation(p, MPI_COMM_SELF, false);
          fc.push_back(r.window.cutting_force);
          fn.push_back(r.window.normal_force);
        }
      const auto mean_and_scatter = [](const std::vector<double> &v) {
        double mean = 0, square = 0;
        for (const double x : v)
          mean += x / v.size();
        for (const double x : v)
          square += (x - mean) * (x - mean);
        return std::make_pair(
          mean, v.size() > 1 ? std::sqrt(square / (v.size() - 1)) : 0.0);
      };
      CuttingPrediction prediction;
      std::tie(prediction.cutting_force, prediction.cutting_scatter) =
        mean_and_scatter(fc);
      std::tie(prediction.normal_force, prediction.normal_scatter) =
        mean_and_scatter(fn);
      return prediction;
    }
  } // namespace discrepancy
} // namespace rockcut
