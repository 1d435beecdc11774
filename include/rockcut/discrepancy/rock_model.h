#ifndef rockcut_discrepancy_rock_model_h
#define rockcut_discrepancy_rock_model_h

#include <deal.II/base/mpi.h>

#include <rockcut/calibration/material_fit.h>
#include <rockcut/discrepancy/cutting_model.h>
#include <rockcut/discrepancy/effect.h>
#include <rockcut/discrepancy/observations.h>

#include <memory>
#include <string>
#include <vector>

namespace rockcut
{
  namespace discrepancy
  {
    /** How the rock model runs its tests. */
    struct RockModelOptions
    {
      /** Strain increments of each triaxial test. */
      unsigned int strain_steps = 200;
      /** The material point's crack-band length, m. */
      double characteristic_length = 1e-3;
      /** The strain rate the base model stands for, 1/s. */
      double reference_rate = 1e-5;
      /** Directory of the run cache ("" for none). */
      std::string cache_directory;
      /** A text that identifies the base model in cache keys. */
      std::string base_key;
      /**
       * Finite-difference step of the base parameters, as a fraction of
       * their start values (larger with cutting tests, whose window forces
       * are rough on small scales).
       */
      double base_step_fraction = 1e-4;
      /**
       * The cut of the cutting tests (the prm's sample, mesh, cutter,
       * contact, erosion, solver and loading subsections); needed only if
       * there are cutting tests.
       */
      std::shared_ptr<const RunParameters> cutting_setup;
      /** How cutting tests are run. */
      CuttingModelOptions cutting;
    };

    /**
     * The rock model under test: the base material with the fitted base
     * parameters (calibration::MaterialFit names) and the effects of the
     * library, predicting every observation by running each triaxial test
     * at a material point of the rock law (the driver the calibration
     * uses) and each cutting test as FE cuts (run_cutting_test). The runs of
     * one predict() call are spread round-robin over the ranks of the
     * communicator and cached on disk, keyed by a hash of the base model, the
     * parameter vector and the test.
     */
    class RockModel : public ParametricModel
    {
    public:
      /** Set up; throws InputError for unknown names. */
      RockModel(const material::MaterialParameters   &base_material,
                const std::vector<std::string>       &base_parameters,
                const std::vector<std::string>       &effects,
                const std::vector<TestSpecification> &tests,
                const std::vector<ObservationInfo>   &observations,
                const RockModelOptions               &options,
                const MPI_Comm                        comm);

      const std::vector<ModelParameter> &
      parameters() const override
      {
        return model_parameters;
      }

      const std::vector<ObservationInfo> &
      observations() const override
      {
        return observed;
      }

      std::vector<std::vector<double>>
      predict(
        const std::vector<std::vector<double>> &parameter_sets) const override;

      unsigned int
      n_runs() const override
      {
        return runs;
      }

      /** Forward runs answered from the cache. */
      unsigned int
      n_cache_hits() const
      {
        return cache_hits;
      }

      /** The configuration (material, rate term) of a parameter vector. */
      ModelConfiguration
      configuration(const std::vector<double> &values) const;

      /** The effects, in the order of their parameters. */
      const std::vector<std::unique_ptr<Effect>> &
      effects() const
      {
        return effect_list;
      }

    private:
      /**
       * Predictions of the observations of triaxial test @p t under @p c
       * (its strength already scaled to the test's rate).
       */
      std::vector<double>
      run_triaxial(const ModelConfiguration &c, const unsigned int t) const;

      /** The same for cutting test @p t. */
      std::vector<double>
      run_cutting(const ModelConfiguration &c, const unsigned int t) const;

      /** Predictions of the observations of test @p t (cached). */
      std::vector<double>
      run_test(const std::vector<double> &values, const unsigned int t) const;

      calibration::MaterialFit             fit;
      std::vector<std::unique_ptr<Effect>> effect_list;
      std::vector<TestSpecification>       tests;
      std::vector<ObservationInfo>         observed;
      /** Observation indices of each test. */
      std::vector<std::vector<unsigned int>> by_test;
      std::vector<ModelParameter>            model_parameters;
      RockModelOptions                       options;
      MPI_Comm                               comm;
      /** Runs and cache hits of all ranks, and of this rank. */
      mutable unsigned int runs = 0, cache_hits = 0;
      mutable unsigned int local_runs = 0, local_hits = 0;
    };
  } // namespace discrepancy
} // namespace rockcut

#endif
