// Tensile damage: a Rankine crack band acting on the tensile part of the
// effective stress only (spectral split), with a strain history that grows
// only while the major principal stress is tensile.
#ifndef rockcut_material_damage_h
#define rockcut_material_damage_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/symmetric_tensor.h>

namespace rockcut
{
  namespace material
  {
    using namespace dealii;

    /**
     * Parameters of subsection "Material/Damage" with its nested subsection
     * "Tension cut-off".
     */
    struct DamageParameters
    {
      /** Whether the rock damages in tension at all. */
      bool enabled = false;
      /** Cap D_max of the tensile damage, in (0, 1]. */
      double max_damage = 0.99;
      /** Viscous regularisation time of D in s (0: none). */
      double viscosity = 0;
      /** Tensile strength f_t in Pa (0: no cut-off). */
      double tensile_strength = 0;
      /** Mode-I fracture energy G_t, J/m^2. */
      double tensile_fracture_energy = 10;
      /**
       * Length L in m of the failure strain 2 G_t/(f_t L); 0 (entry value
       * 'element') the element's characteristic length (crack band), a
       * positive value a fixed material length.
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
      /** The damage D that scales the tensile stress (after viscosity). */
      double damage = 0;
      /** The rate-independent tensile damage D_t that D tends to. */
      double tensile_damage = 0;
      /**
       * The tensile history kappa: the largest value so far of
       * <sigma_1>/E + e_t, sigma_1 the major principal effective stress and
       * e_t the plastic strain accumulated along the major principal
       * direction while sigma_1 was tensile after the crack had started
       * (sigma_1 reached f_t).
       */
      double tensile_kappa = 0;
      /** e_t, the plastic strain accumulated in tension. */
      double tensile_plastic_strain = 0;
      /**
       * The major principal effective stress (total: with the initial
       * stress), Pa: a crack with D at its cap is open where it is >= 0.
       */
      double effective_major_stress = 0;
    };

    /**
     * Tensile damage on the tensile part of the effective stress
     * sigma_eff (the plastic stress with the geostatic part in it): with the
     * spectral split sigma_eff = sigma^- + sigma^+, sigma^+ = sum <s_i>
     * n_i (x) n_i, the stress is
     *   sigma = sigma^- + (1 - D) sigma^+,
     * so compression keeps its full stiffness and the confinement must be
     * overcome before a crack grows. With kappa_0 = f_t/E and the failure
     * strain eps_f = 2 G_t/(f_t L), the major stress follows
     * f_t (eps_f - kappa)/(eps_f - kappa_0) while kappa grows past kappa_0:
     *   D_t = 1 - f_t (eps_f - kappa)/((eps_f - kappa_0) sigma_1),
     * which softens uniaxial tension linearly from f_t to 0 at eps_f and
     * dissipates G_t/L per unit volume. kappa grows only while sigma_1 is
     * tensile, and the plastic strain counts only once sigma_1 has reached
     * f_t, so compressive shear (whose dilatancy extends the point along a
     * major stress barely above zero) leaves the tensile strength intact.
     * D_t is capped at D_max; with a viscosity eta the applied damage
     * follows dD/dt = (D_t - D)/eta (backward Euler).
     */
    class DamageModel
    {
    public:
      /** Build from the parameters and Young's modulus (Pa). */
      DamageModel(const DamageParameters &parameters,
                  const double            youngs_modulus);

      /** A model without damage. */
      DamageModel() = default;

      /** Whether tensile damage is switched on. */
      bool
      enabled() const
      {
        return parameters.enabled && parameters.tensile_strength > 0;
      }

      /**
       * The updated damage state at a point whose effective stress is
       * @p effective_stress (tension positive) after a plastic strain
       * increment @p plastic_strain_increment, from the committed state
       * @p committed, for an element of characteristic length
       * @p element_length (m) over the time increment @p dt (s).
       */
      DamageState
      update(const DamageState           &committed,
             const SymmetricTensor<2, 3> &effective_stress,
             const SymmetricTensor<2, 3> &plastic_strain_increment,
             const double                 element_length,
             const double                 dt) const;

      /**
       * The stress sigma^- + (1 - D) sigma^+ of the effective stress
       * @p effective_stress for the damage @p damage.
       */
      static SymmetricTensor<2, 3>
      degrade(const SymmetricTensor<2, 3> &effective_stress,
              const double                 damage);

      /** D_max. */
      double
      max_damage() const
      {
        return parameters.max_damage;
      }

      /** The failure strain eps_f for an element length (m). */
      double
      failure_strain(const double element_length) const;

    private:
      /** D_t for the history kappa and the major effective stress. */
      double
      tensile_damage(const double kappa,
                     const double major_stress,
                     const double element_length) const;

      DamageParameters parameters;
      double           youngs_modulus = 1;
    };
  } // namespace material
} // namespace rockcut

#endif
