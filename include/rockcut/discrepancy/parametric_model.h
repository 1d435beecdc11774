#ifndef rockcut_discrepancy_parametric_model_h
#define rockcut_discrepancy_parametric_model_h

#include <string>
#include <vector>

namespace rockcut
{
  namespace discrepancy
  {
    /**
     * One parameter of a model under test: a base parameter (fitted from
     * the start) or the parameter of a candidate effect, whose value 0 means
     * the effect is absent.
     */
    struct ModelParameter
    {
      /** Name of the parameter. */
      std::string name;
      /** Effect it belongs to; empty for a base parameter. */
      std::string effect;
      /** Value where the search starts (0 for an effect), SI. */
      double start = 0;
      /** Bounds, SI. */
      double lower = 0, upper = 0;
      /** Finite-difference step, SI. */
      double step = 0;
      /** Effects that must be in the model before this one is tested. */
      std::vector<std::string> prerequisites;
      /** Unit shown in reports, and the factor from SI to it. */
      std::string unit;
      /** SI value times unit_factor is the value in @p unit. */
      double unit_factor = 1;
    };

    /** One measured value as the model sees it. */
    struct ObservationInfo
    {
      /** The measured value, SI. */
      double value = 0;
      /** Its 1-sigma uncertainty, SI. */
      double sigma = 1;
      /** The test it belongs to. */
      std::string test_id;
      /** The quantity measured. */
      std::string channel;
      /** The part of the curve (pre-peak, peak, post-peak, steady). */
      std::string block;
      /** The abscissa (e.g. axial strain), SI. */
      double x = 0;
    };

    /**
     * A model that predicts every observation from a full parameter vector
     * (base parameters first, then one entry per effect parameter). The
     * discrepancy workflow sees nothing else of it, so the same workflow
     * runs on the rock model and on the linear model of its tests.
     */
    class ParametricModel
    {
    public:
      virtual ~ParametricModel() = default;

      /** The parameters, base ones first. */
      virtual const std::vector<ModelParameter> &
      parameters() const = 0;

      /** The observations, in the order of the predictions. */
      virtual const std::vector<ObservationInfo> &
      observations() const = 0;

      /**
       * The predictions of every observation for each of several full
       * parameter vectors. The evaluations are independent, so an
       * implementation may spread them over MPI ranks; it must return the
       * same result on every rank.
       */
      virtual std::vector<std::vector<double>>
      predict(const std::vector<std::vector<double>> &parameter_sets) const = 0;

      /** Number of forward runs made so far (cache hits excluded). */
      virtual unsigned int
      n_runs() const
      {
        return 0;
      }
    };
  } // namespace discrepancy
} // namespace rockcut

#endif
