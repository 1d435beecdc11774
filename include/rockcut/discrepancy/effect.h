#ifndef rockcut_discrepancy_effect_h
#define rockcut_discrepancy_effect_h

#include <rockcut/discrepancy/parametric_model.h>
#include <rockcut/material/rock_material.h>

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace rockcut
{
  namespace discrepancy
  {
    /** The kinds of test in tests.csv. */
    enum class TestKind
    {
      triaxial,
      cutting
    };

    /**
     * Everything an effect may change: the rock law and the rate and
     * interface terms that live outside it.
     */
    struct ModelConfiguration
    {
      /** The rock law. */
      material::MaterialParameters material;
      /**
       * Logarithmic rate sensitivity C of the strength: the hardening table
       * is scaled by 1 + C ln(rate / reference rate).
       */
      double rate_sensitivity = 0;
      /** The strain rate the base model stands for, 1/s. */
      double reference_rate = 1e-5;
      /** Cutter-rock friction coefficient. */
      double interface_friction = 0;
      /** Thickness of crushed material built up on the cutter face, m. */
      double build_up_thickness = 0;
    };

    /**
     * A physical effect the base model may be missing: a real extension of
     * the simulator's physics with one parameter (or a few) whose value 0
     * means absent. An effect declares its parameters (bounds, finite-
     * difference step), the test kinds it affects and the effects it needs.
     */
    class Effect
    {
    public:
      virtual ~Effect() = default;

      /** The name under which the effect is registered. */
      virtual std::string
      name() const = 0;

      /** One line saying what the effect is physically. */
      virtual std::string
      description() const = 0;

      /** Its parameters; the effect field is filled in by the registry. */
      virtual std::vector<ModelParameter>
      parameters() const = 0;

      /** The test kinds whose predictions it can change. */
      virtual std::vector<TestKind>
      affected_kinds() const = 0;

      /** Effects that must already be in the model. */
      virtual std::vector<std::string>
      prerequisites() const
      {
        return {};
      }

      /**
       * Switch the effect on in @p configuration with the parameter
       * values @p values (SI, one per parameter). Values 0 must leave the
       * configuration unchanged.
       */
      virtual void
      apply(const std::vector<double> &values,
            ModelConfiguration        &configuration) const = 0;
    };

    /**
     * The effect library: effects register a factory under their name (see
     * ROCKCUT_REGISTER_EFFECT) and are created by name.
     */
    class EffectRegistry
    {
    public:
      /** Makes an effect. */
      using Factory = std::function<std::unique_ptr<Effect>()>;

      /** Register @p factory under @p name; returns true. */
      static bool
      add(const std::string &name, Factory factory);

      /** Create the effect @p name; throws if it is not registered. */
      static std::unique_ptr<Effect>
      create(const std::string &name);

      /** The registered names, sorted. */
      static std::vector<std::string>
      names();

    private:
      static std::map<std::string, Factory> &
      factories();
    };
  } // namespace discrepancy
} // namespace rockcut

/** Register the Effect subclass @p Class under the string @p name. */
#define ROCKCUT_REGISTER_EFFECT(Class, name)                             \
  namespace                                                              \
  {                                                                      \
    const bool Class##_registered =                                      \
      rockcut::discrepancy::EffectRegistry::add(name, []() {             \
        return std::unique_ptr<rockcut::discrepancy::Effect>(new Class); \
      });                                                                \
  }

#endif
