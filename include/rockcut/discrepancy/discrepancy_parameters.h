#ifndef rockcut_discrepancy_discrepancy_parameters_h
#define rockcut_discrepancy_discrepancy_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <string>
#include <utility>
#include <vector>

namespace rockcut
{
  namespace discrepancy
  {
    using namespace dealii;

    /** Parameters of subsection "Discrepancy". */
    struct DiscrepancyParameters
    {
      /** tests.csv (resolved beside the prm). */
      std::string tests_file;
      /** observations.csv (resolved beside the prm). */
      std::string observations_file;
      /** Base parameters fitted from the start (MaterialFit names). */
      std::vector<std::string> base_parameters = {"initial strength"};
      /** Candidate effects (registered names); empty: all. */
      std::vector<std::string> candidate_effects;
      /** Family-wise significance level. */
      double significance = 0.01;
      /** Largest number of rounds. */
      unsigned int max_rounds = 6;
      /** Strain increments of each simulated test. */
      unsigned int strain_steps = 200;
      /** Crack-band length of the material point, m. */
      double characteristic_length = 1e-3;
      /** Strain rate the base model stands for, 1/s. */
      double reference_rate = 1e-5;
      /** Whether runs are cached in the output directory. */
      bool cache = true;
      /** Function and parameter tolerance of each fit. */
      double fit_tolerance = 1e-10;
      /** Whether a refit fits from its best start only ('best'). */
      bool screen_refit_starts = false;
      /** Staggered FE cuts per cutting test. */
      unsigned int cutting_realisations = 4;
      /** Start of a cutting test's force window, fraction of the cut. */
      double cutting_window_start = 0.3;

      /** Declare the entries. */
      static void
      declare(ParameterHandler &prm);
      /** Read the entries. */
      void
      parse(ParameterHandler &prm);
    };

    /** Parameters of subsection "Synthetic data". */
    struct SyntheticDataParameters
    {
      /** tests.csv of the tests to simulate (resolved beside the prm). */
      std::string tests_file;
      /** Hidden effects: (name, value in the effect's report unit). */
      std::vector<std::pair<std::string, double>> hidden_effects;
      /** Observations per test and channel. */
      unsigned int points_per_curve = 25;
      /** Largest axial strain observed. */
      double max_axial_strain = 0.01;
      /** Strain increments of the simulation (finer than a fit's). */
      unsigned int strain_steps = 800;
      /** Noise: sigma = absolute + relative |q| for the stress, Pa. */
      double stress_noise = 1e6;
      /** Relative part of the stress noise. */
      double relative_stress_noise = 0.01;
      /** Noise of the volumetric strain (0: no volumetric channel). */
      double volumetric_noise = 0;
      /** Seed of the noise. */
      unsigned int seed = 1;
      /** Factor on the cut steps of a cutting test (finer than a fit's). */
      unsigned int cutting_steps_factor = 1;
      /** Staggered cuts per cutting test. */
      unsigned int cutting_realisations = 8;
      /** Noise of a window-mean force: absolute (N) + relative. */
      double force_noise = 10, relative_force_noise = 0.04;

      /** Declare the entries. */
      static void
      declare(ParameterHandler &prm);
      /** Read the entries. */
      void
      parse(ParameterHandler &prm);
    };
  } // namespace discrepancy
} // namespace rockcut

#endif
