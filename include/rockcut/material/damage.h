// Damage by elasticity degradation: ductile (plastic-displacement) damage
// initiated at the midpoint between yield and ultimate stress, with mesh
// regularisation by a fracture energy, and an optional Rankine tension
// cut-off with its own tensile damage.
#ifndef rockcut_material_damage_h
#define rockcut_material_damage_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/symmetric_tensor.h>

#include <rockcut/material/hardening_table.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace rockcut
{
  namespace material
  {
    using namespace dealii;

    /** How the ductile damage grows after initiation. */
    enum class DamageEvolution
    {
      /** The stress falls linearly in the plastic displacement. */
      linear,
      /** The stress falls exponentially in the plastic displacement. */
      exponential
    };

    /**
     * Parameters of subsection "Material/Damage", with the nested
     * subsection "Tension cut-off".
     */
    struct DamageParameters
    {
      /** Whether the rock damages at all. */
      bool enabled = false;
      /**
       * Where damage starts on the hardening curve: at the stress
       * sigma_y0 + f (sigma_u - sigma_y0) (f = 0.5: the midpoint of Aubertin
       * & Simon 1997, as in the paper).
       */
      double initiation_fraction = 0.5;
      /**
       * (stress triaxiality, factor) pairs scaling the initiation strain;
       * empty for none. Triaxiality is -p/q (negative in compression).
       */
      std::vector<std::pair<double, double>> triaxiality_table;
      /** Shape of the softening. */
      DamageEvolution evolution = DamageEvolution::linear;
      /** Fracture energy of the ductile damage, J/m^2. */
      double fracture_energy = 100;
      /**
       * Length L in m that turns the ductile damage's plastic strain into
       * the plastic displacement u = L (eps_p - eps_i); 0 (the default,
       * entry value 'element') takes the element's characteristic length
       * (crack band), a positive value a fixed material length.
       */
      double regularisation_length = 0;
      /** Cap of the damage variable, in (0, 1]. */
      double max_damage = 0.99;
      /** Viscous regularisation time of D in s (0: none). */
      double viscosity = 0;
      /** Tensile strength of the Rankine cut-off in Pa (0: no cut-off). */
      double tensile_strength = 0;
      /** Mode-I fracture energy of the tensile damage, J/m^2. */
      double tensile_fracture_energy = 10;
      /**
       * Length L in m of the tensile damage's failure strain 2 G_t/(f_t L);
       * 0 (entry value 'element') the element's characteristic length
       * (crack band), a positive value a fixed material length.
       */
      double tensile_regularisation_length = 0;

      /** Declare the entries of subsection "Damage". */
      static void
      declare(ParameterHandler &prm);
      /** Read and check the entries of subsection "Damage". */
      void
      parse(ParameterHandler &prm);
    };

    /** The damage part of a quadrature point's history. */
    struct DamageState
    {
      /** The damage D that scales the stress (after regularisation). */
      double damage = 0;
      /** The ductile (compressive) damage before regularisation. */
      double ductile_damage = 0;
      /** The tensile damage before regularisation. */
      double tensile_damage = 0;
      /**
       * Largest major principal value of sigma_eff/E + eps_p so far: the
       * tensile strain measure of the cut-off (the total strain in a
       * uniaxial test, also after the cone has yielded).
       */
      double tensile_kappa = 0;
      /** Whether the ductile damage has initiated. */
      bool initiated = false;

      /**
       * The rate-independent damage 1 - (1 - D_d)(1 - D_t), capped at
       * @p max_damage: what the applied damage tends to.
       */
      double
      rate_independent_damage(const double max_damage) const
      {
        return std::min(max_damage,
                        1 - (1 - ductile_damage) * (1 - tensile_damage));
      }
    };

    /**
     * The damage law. Ductile damage: with epsilon_i the equivalent plastic
     * strain at which damage initiates, sigma_i = sigma_c(epsilon_i) and the
     * plastic displacement u = L_e (epsilon_p - epsilon_i) after initiation
     * (L_e the element's characteristic length), the stress of a uniaxial
     * test follows a softening curve sigma_i s(u), linear
     * s = 1 - u/u_f with u_f = 2 G_f / sigma_i, or exponential
     * s = exp(-sigma_i u / G_f); both dissipate exactly G_f per unit crack
     * area, as ABAQUS' ductile damage defines G_f. The damage that achieves
     * this curve on top of the hardening effective stress is
     *   D_d = 1 - sigma_i s(u) / sigma_c(epsilon_p).
     * Tensile damage (Rankine cut-off, crack band): with kappa the largest
     * major principal value of sigma_eff/E + eps_p so far, kappa_0 = f_t/E
     * and the failure strain eps_f = 2 G_t/(f_t L_e), the major principal
     * stress follows f_t (eps_f - kappa)/(eps_f - kappa_0) once kappa
     * exceeds kappa_0:
     *   D_t = 1 - f_t (eps_f - kappa)/((eps_f - kappa_0) sigma_eff_1),
     * which softens a uniaxial tension test linearly from f_t to 0 at
     * eps_f and dissipates G_t per unit crack area, whether or not the cone
     * yields in tension meanwhile. Both combine as
     * 1 - D = (1 - D_d)(1 - D_t), capped at D_max; with a viscosity eta the
     * applied damage follows D' = (D - D')/eta (backward Euler).
     */
    class DamageModel
    {
    public:
      /**
       * Build from the parameters, the hardening table of sigma_c (Pa) and
       * Young's modulus (Pa).
       */
      DamageModel(const DamageParameters &parameters,
                  const HardeningTable   &sigma_c_table,
                  const double            youngs_modulus);

      /** A model without damage. */
      DamageModel() = default;

      /** Whether damage is switched on. */
      bool
      enabled() const
      {
        return parameters.enabled;
      }

      /** The equivalent plastic strain at initiation for a triaxiality. */
      double
      initiation_strain(const double triaxiality) const;

      /** The stress sigma_c at initiation (without triaxiality). */
      double
      initiation_stress() const
      {
        return sigma_i;
      }

      /**
       * The updated damage state at a point whose effective (undamaged)
       * stress is @p effective_stress (tension positive), plastic strain
       * @p plastic_strain and equivalent plastic strain
       * @p eq_plastic_strain, starting from the
       * committed state @p committed, for an element of characteristic
       * length @p element_length (m) over the time increment @p dt (s).
       */
      DamageState
      update(const DamageState           &committed,
             const SymmetricTensor<2, 3> &effective_stress,
             const SymmetricTensor<2, 3> &plastic_strain,
             const double                 eq_plastic_strain,
             const double                 element_length,
             const double                 dt) const;

      /** D_max. */
      double
      max_damage() const
      {
        return parameters.max_damage;
      }

    private:
      /** The ductile damage for a plastic strain past initiation. */
      double
      ductile_damage(const double eq_plastic_strain,
                     const double initiation,
                     const double element_length) const;

      /**
       * The tensile damage for the history variable kappa and the effective
       * major principal stress.
       */
      double
      tensile_damage(const double kappa,
                     const double effective_major_stress,
                     const double element_length) const;

      DamageParameters parameters;
      HardeningTable   sigma_c{{{0.0, 1.0}}};
      double           youngs_modulus = 1;
      double           strain_i       = 0;
      double           sigma_i        = 1;
    };
  } // namespace material
} // namespace rockcut

#endif
