// The rock's constitutive law: a plasticity model in the effective stress,
// with tensile damage on the tensile part of it.
#ifndef rockcut_material_rock_law_h
#define rockcut_material_rock_law_h

#include <rockcut/material/damage.h>
#include <rockcut/material/plasticity_model.h>

#include <memory>

namespace rockcut
{
  namespace material
  {
    /**
     * Plasticity with tensile damage: the plastic return gives the
     * effective stress sigma_eff (geostatic part included); the damage model
     * updates D from sigma_eff and the plastic strain increment; the stress
     * is sigma_eff with its tensile part scaled by 1 - D (DamageModel::
     * degrade). Compression is never degraded: compressive failure is the
     * softening inside the plasticity. Where the plasticity's own tangent is
     * consistent and no damage acts, evaluate() returns it; wherever a
     * plasticity without a consistent tangent yields or damage acts, the
     * tangent is the one-sided difference of the whole update, each strain
     * component stepped in the direction of its sign, so that mirrored
     * points get mirrored tangents; it is then not symmetric.
     */
    class RockLaw
    {
    public:
      /** Plasticity @p plasticity with the damage @p damage (none by default).
       */
      explicit RockLaw(std::shared_ptr<const PlasticityModel> plasticity,
                       const DamageModel &damage = DamageModel());

      /**
       * Stress, tangent and history for the total strain @p strain from the
       * committed history @p committed and the initial stress
       * @p initial_stress over the time increment @p time_increment (s),
       * for an element of characteristic length @p element_length (m).
       */
      MaterialResponse
      evaluate(const SymmetricTensor<2, 3> &strain,
               const MaterialPointState    &committed,
               const SymmetricTensor<2, 3> &initial_stress,
               const double                 time_increment = 0,
               const double                 element_length = 1e-3) const;

      /**
       * The stress and history of evaluate() without the tangent (which
       * costs six further evaluations where the point yields or damages):
       * what an explicit time integrator needs. response.tangent is zero.
       */
      MaterialResponse
      evaluate_stress(const SymmetricTensor<2, 3> &strain,
                      const MaterialPointState    &committed,
                      const SymmetricTensor<2, 3> &initial_stress,
                      const double                 time_increment = 0,
                      const double                 element_length = 1e-3) const;

      /** The plastic part. */
      const PlasticityModel &
      plasticity() const
      {
        return *plastic;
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
        return plastic->elasticity();
      }

    private:
      /** The plastic return followed by the damage update and split. */
      MaterialResponse
      response(const SymmetricTensor<2, 3> &strain,
               const MaterialPointState    &committed,
               const SymmetricTensor<2, 3> &initial_stress,
               const double                 time_increment,
               const double                 element_length) const;

      /** The one-sided difference tangent of response(). */
      SymmetricTensor<4, 3>
      difference_tangent(const SymmetricTensor<2, 3> &strain,
                         const MaterialPointState    &committed,
                         const SymmetricTensor<2, 3> &initial_stress,
                         const double                 time_increment,
                         const double                 element_length,
                         const SymmetricTensor<2, 3> &stress) const;

      std::shared_ptr<const PlasticityModel> plastic;
      DamageModel                            damage_model;
    };
  } // namespace material
} // namespace rockcut

#endif
