#include <rockcut/discrepancy/cutting_model.h>
#include <rockcut/geometry/rock_sample.h>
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
                             const CuttingModelOptions &options,
                             const unsigned int         k)
      {
        RunParameters p   = setup;
        p.simulation_type = SimulationType::cutting;
        p.material        = c.material;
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
          geometry::groove_cell_size(p.sample, p.refinement);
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
                     const CuttingModelOptions &options)
    {
      CuttingPrediction prediction;
      for (unsigned int k = 0; k < options.realisations; ++k)
        {
          const solver::RunResult r = solver::run_simulation(
            realisation_parameters(setup, test, c, options, k),
            MPI_COMM_SELF,
            false);
          prediction.cutting_force +=
            r.window.cutting_force / options.realisations;
          prediction.normal_force +=
            r.window.normal_force / options.realisations;
        }
      return prediction;
    }
  } // namespace discrepancy
} // namespace rockcut
