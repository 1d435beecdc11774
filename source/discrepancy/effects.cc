// The effect library. Each effect is a real extension of the rock law (or
// of the test's loading) with a parameter whose value 0 leaves the model
// unchanged, and registers itself by name.
#include <rockcut/discrepancy/effect.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rockcut
{
  namespace discrepancy
  {
    bool
    EffectRegistry::add(const std::string &name, Factory factory)
    {
      factories()[name] = std::move(factory);
      return true;
    }

    std::unique_ptr<Effect>
    EffectRegistry::create(const std::string &name)
    {
      const auto found = factories().find(name);
      if (found == factories().end())
        throw std::invalid_argument("unknown effect '" + name + "'");
      return found->second();
    }

    std::vector<std::string>
    EffectRegistry::names()
    {
      std::vector<std::string> result;
      for (const auto &entry : factories())
        result.push_back(entry.first);
      return result;
    }

    std::map<std::string, EffectRegistry::Factory> &
    EffectRegistry::factories()
    {
      static std::map<std::string, Factory> registry;
      return registry;
    }

    namespace
    {
      const double degree = M_PI / 180;

      /** A parameter of an effect. */
      ModelParameter
      effect_parameter(const std::string &name,
                       const double       upper,
                       const double       step,
                       const std::string &unit,
                       const double       unit_factor)
      {
        ModelParameter p;
        p.name        = name;
        p.start       = 0;
        p.lower       = 0;
        p.upper       = upper;
        p.step        = step;
        p.unit        = unit;
        p.unit_factor = unit_factor;
        return p;
      }

      /**
       * An effect of the library: its name, description, one parameter,
       * the test kinds it affects (both) and its prerequisites are data;
       * each subclass says how it changes the model.
       */
      class LibraryEffect : public Effect
      {
      public:
        LibraryEffect(const std::string              &name,
                      const std::string              &description,
                      const ModelParameter           &parameter,
                      const std::vector<std::string> &prerequisites = {})
          : effect_name(name)
          , effect_description(description)
          , parameter(parameter)
          , needs(prerequisites)
        {}
        std::string
        name() const override
        {
          return effect_name;
        }
        std::string
        description() const override
        {
          return effect_description;
        }
        std::vector<ModelParameter>
        parameters() const override
        {
          return {parameter};
        }
        std::vector<TestKind>
        affected_kinds() const override
        {
          return {TestKind::triaxial, TestKind::cutting};
        }
        std::vector<std::string>
        prerequisites() const override
        {
          return needs;
        }

      private:
        std::string              effect_name, effect_description;
        ModelParameter           parameter;
        std::vector<std::string> needs;
      };

      /**
       * Pressure-dependent strength: the Drucker-Prager friction angle
       * grows by phi (the cone matched to Mohr-Coulomb as the base selects).
       */
      class PressureDependentStrength : public LibraryEffect
      {
      public:
        PressureDependentStrength()
          : LibraryEffect("pressure-dependent strength",
                          "strength rising with confinement: the friction "
                          "angle of the yield cone grows by the parameter",
                          effect_parameter("added friction angle",
                                           60 * degree,
                                           0.5 * degree,
                                           "deg",
                                           1 / degree))
        {}
        void
        apply(const std::vector<double> &v,
              ModelConfiguration        &c) const override
        {
          c.material.yield.friction_angle += v[0];
        }
      };

      /**
       * Strain hardening: the hardening table gains H times the equivalent
       * plastic strain (up to 0.1, flat beyond as the table is; without
       * extending the table where the rock softens past its end).
       */
      class StrainHardening : public LibraryEffect
      {
      public:
        StrainHardening()
          : LibraryEffect(
              "strain hardening",
              "yield stress growing with plastic strain: the "
              "table gains H times the equivalent plastic strain",
              effect_parameter("hardening modulus", 200e9, 0.2e9, "GPa", 1e-9))
        {}
        void
        apply(const std::vector<double> &v,
              ModelConfiguration        &c) const override
        {
          if (v[0] <= 0)
            return;
          auto        &table      = c.material.hardening.table;
          const double last_value = table.back().second;
          for (auto &point : table)
            point.second += v[0] * point.first;
          // Where the rock softens past the table's end, the end (the
          // peak) stays where it is.
          if (table.back().first < 0.1 && !c.material.softening.enabled)
            table.emplace_back(0.1, last_value + v[0] * 0.1);
        }
      };

      /**
       * Post-peak softening: the strength falls past the end of the base's
       * hardening table by the fraction v (the parameter) of its last value,
       * over the base's 'Softening/Softening strain', with the friction
       * kept.
       */
      class PostPeakSoftening : public LibraryEffect
      {
      public:
        PostPeakSoftening()
          : LibraryEffect("post-peak softening",
                          "the strength falling after the peak by the "
                          "parameter's fraction of it, the friction kept",
                          effect_parameter("strength drop", 1.0, 0.02, "", 1))
        {}
        void
        apply(const std::vector<double> &v,
              ModelConfiguration        &c) const override
        {
          if (v[0] <= 0)
            return;
          auto &softening   = c.material.softening;
          softening.enabled = true;
          softening.residual_strength =
            (1 - std::min(v[0], 1.0)) *
            c.material.hardening.table.back().second;
        }
      };

      /**
       * Confinement-dependent ductility: the softening strain grows with
       * the mean pressure p as 1 + k p, k the parameter (1/Pa), so that
       * confined rock softens more slowly.
       */
      class ConfinementDependentDuctility : public LibraryEffect
      {
      public:
        ConfinementDependentDuctility()
          : LibraryEffect(
              "confinement-dependent ductility",
              "softening spread over a larger strain under "
              "confinement: softening strain times 1 + k p",
              effect_parameter("ductility slope", 1e-6, 1e-9, "1/GPa", 1e9),
              {"post-peak softening"})
        {}
        void
        apply(const std::vector<double> &v,
              ModelConfiguration        &c) const override
        {
          if (v[0] <= 0)
            return;
          c.material.softening.ductility_pressure = 1 / v[0];
        }
      };

      /**
       * Rate dependence: a logarithmic viscous overstress, the strength
       * scaled by 1 + C ln(rate / reference rate) at the test's strain rate
       * (Johnson-Cook form); at the reference rate it has no effect.
       */
      class RateDependence : public LibraryEffect
      {
      public:
        RateDependence()
          : LibraryEffect(
              "rate dependence",
              "viscous overstress: strength times 1 + C ln(rate "
              "/ reference rate)",
              effect_parameter("rate sensitivity", 0.2, 0.004, "", 1))
        {}
        void
        apply(const std::vector<double> &v,
              ModelConfiguration        &c) const override
        {
          c.rate_sensitivity += v[0];
        }
      };

      /**
       * Tension cut-off: the Rankine cut-off of the damage law with tensile
       * strength 1/w, w the parameter (tensile weakness, 1/Pa).
       */
      class TensionCutOff : public LibraryEffect
      {
      public:
        TensionCutOff()
          : LibraryEffect(
              "tension cut-off",
              "Rankine tensile failure at f_t = 1/w, w the "
              "parameter",
              effect_parameter("tensile weakness", 1e-6, 1e-8, "1/MPa", 1e6))
        {}
        void
        apply(const std::vector<double> &v,
              ModelConfiguration        &c) const override
        {
          if (v[0] <= 0)
            return;
          c.material.damage.enabled          = true;
          c.material.damage.tensile_strength = 1 / v[0];
        }
      };

      /**
       * An effect of the cutter-rock interface, which only cutting tests
       * see.
       */
      class InterfaceEffect : public LibraryEffect
      {
      public:
        using LibraryEffect::LibraryEffect;
        std::vector<TestKind>
        affected_kinds() const override
        {
          return {TestKind::cutting};
        }
      };

      /**
       * Cutter-rock interface friction: Coulomb friction on the cutter face
       * and chamfer, the coefficient of 'Contact/Friction coefficient'
       * raised by the parameter.
       */
      class InterfaceFriction : public InterfaceEffect
      {
      public:
        InterfaceFriction()
          : InterfaceEffect(
              "interface friction",
              "Coulomb friction between cutter and rock: the "
              "friction coefficient grows by the parameter",
              effect_parameter("added friction coefficient", 1.0, 0.15, "", 1))
        {}
        void
        apply(const std::vector<double> &v,
              ModelConfiguration        &c) const override
        {
          c.interface_friction += v[0];
        }
      };

      /**
       * Crushed-material build-up on the cutter face: a rigid wedge of
       * compacted crushed rock on the face, the parameter its thickness at
       * the original surface ('Cutter/Build-up thickness').
       */
      class BuildUp : public InterfaceEffect
      {
      public:
        BuildUp()
          : InterfaceEffect(
              "build-up",
              "crushed rock built up on the cutter face: a "
              "wedge as thick as the parameter at the original "
              "surface, a more negative rake face",
              effect_parameter("build-up thickness", 1e-3, 0.1e-3, "mm", 1e3))
        {}
        void
        apply(const std::vector<double> &v,
              ModelConfiguration        &c) const override
        {
          c.build_up_thickness += v[0];
        }
      };
    } // namespace

    ROCKCUT_REGISTER_EFFECT(PressureDependentStrength,
                            "pressure-dependent strength")
    ROCKCUT_REGISTER_EFFECT(StrainHardening, "strain hardening")
    ROCKCUT_REGISTER_EFFECT(PostPeakSoftening, "post-peak softening")
    ROCKCUT_REGISTER_EFFECT(ConfinementDependentDuctility,
                            "confinement-dependent ductility")
    ROCKCUT_REGISTER_EFFECT(RateDependence, "rate dependence")
    ROCKCUT_REGISTER_EFFECT(TensionCutOff, "tension cut-off")
    ROCKCUT_REGISTER_EFFECT(InterfaceFriction, "interface friction")
    ROCKCUT_REGISTER_EFFECT(BuildUp, "build-up")
  } // namespace discrepancy
} // namespace rockcut
