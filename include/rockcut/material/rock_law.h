// The rock's constitutive law: Drucker-Prager plasticity in the effective
// (undamaged) stress, degraded by damage.
#ifndef rockcut_material_rock_law_h
#define rockcut_material_rock_law_h

#include <rockcut/material/damage.h>
#include <rockcut/material/drucker_prager_plasticity.h>

namespace rockcut
{
  namespace material
  {
    /**
     * Plasticity-damage: the plastic return gives the effective stress
     * sigma_eff and its tangent C_ep; the damage model updates D from the
     * plastic strain and sigma_eff; the stress is
     *   sigma = (1 - D) sigma_eff.
     * Before damage initiates the tangent is C_ep, exact. Once it has
     * initiated (or D > 0, e.g. in tension), the tangent is the one-sided
     * difference of the whole update (return mapping and damage), each
     * strain component stepped in the direction of its sign, so that Newton
     * keeps converging quadratically while the rock softens, the tangent
     * does not switch form between iterates, and mirrored points get
     * mirrored tangents; it is then not symmetric.
     */
    class RockLaw
    {
    public:
      /** Plasticity without damage. */
      RockLaw(const DruckerPragerPlasticity &plasticity);

      /** Plasticity with damage. */
      RockLaw(const DruckerPragerPlasticity &plasticity,
              const DamageModel             &damage);

      /**
       * Stress, tangent and history for the total strain @p strain from the
       * committed history, as DruckerPragerPlasticity::evaluate, for an
       * element of characteristic length @p element_length (m).
       */
      MaterialResponse
      evaluate(const SymmetricTensor<2, 3> &strain,
               const MaterialPointState    &committed,
               const SymmetricTensor<2, 3> &initial_stress,
               const double                 time_increment = 0,
               const double                 element_length = 1e-3) const;

      /**
       * The stress and history of evaluate() without the tangent (which
       * for a damaged point costs six further evaluations): what an
       * explicit time integrator needs. response.tangent is left zero.
       */
      MaterialResponse
      evaluate_stress(const SymmetricTensor<2, 3> &strain,
                      const MaterialPointState    &committed,
                      const SymmetricTensor<2, 3> &initial_stress,
                      const double                 time_increment = 0,
                      const double                 element_length = 1e-3) const;

      /** The plastic part. */
      const DruckerPragerPlasticity &
      plasticity() const
      {
        return plastic;
      }

      /** The damage part. */
      const DamageModel &
      damage() const
      {
        return damage_model;
      }

      /** The elasticity. */
      const IsotropicElasticity &
      elasticity() const
      {
        return plastic.elasticity();
      }

    private:
      /**
       * The plastic return followed by the damage update: stress
       * (1 - D) sigma_eff and tangent (1 - D) C_ep.
       */
      MaterialResponse
      damaged_response(const SymmetricTensor<2, 3> &strain,
                       const MaterialPointState    &committed,
                       const SymmetricTensor<2, 3> &initial_stress,
                       const double                 time_increment,
                       const double                 element_length) const;

      /** The tangent of a point whose damage grows: one-sided differences. */
      SymmetricTensor<4, 3>
      damaged_tangent(const SymmetricTensor<2, 3> &strain,
                      const MaterialPointState    &committed,
                      const SymmetricTensor<2, 3> &initial_stress,
                      const double                 time_increment,
                      const double                 element_length,
                      const SymmetricTensor<2, 3> &stress) const;

      DruckerPragerPlasticity plastic;
      DamageModel             damage_model;
    };
  } // namespace material
} // namespace rockcut

#endif
