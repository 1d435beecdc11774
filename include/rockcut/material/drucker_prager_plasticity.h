// Small-strain Drucker-Prager plasticity with tabular hardening: return
// mapping to the cone or its apex, with the consistent tangent.
#ifndef rockcut_material_drucker_prager_plasticity_h
#define rockcut_material_drucker_prager_plasticity_h

#include <deal.II/base/symmetric_tensor.h>

#include <rockcut/material/elasticity.h>
#include <rockcut/material/hardening_table.h>
#include <rockcut/material/plasticity_model.h>
#include <rockcut/material/yield_surface.h>

namespace rockcut
{
  namespace material
  {
    using namespace dealii;

    /**
     * Drucker-Prager plasticity with isotropic tabular hardening of sigma_c.
     * The stress is sigma = sigma_0 + C : (eps - eps_p), with sigma_0 the
     * initial (geostatic) stress. The update is a closest-point-type return
     * in the p-q plane, solved exactly for piecewise-linear hardening; if the
     * return would overshoot the apex (q < 0), the stress is returned to the
     * apex, the deviatoric plastic strain taking the whole trial deviator
     * and the volumetric plastic strain closing the pressure gap.
     */
    class DruckerPragerPlasticity : public PlasticityModel
    {
    public:
      /**
       * Build from elasticity, the cone and the hardening table whose
       * ordinates are already sigma_c in Pa.
       */
      DruckerPragerPlasticity(const IsotropicElasticity &elasticity,
                              const DruckerPragerCone   &cone,
                              const HardeningTable      &sigma_c_table,
                              const double               relaxation_time = 0);

      /**
       * Evaluate the stress, tangent and new history for the total 3D
       * strain @p strain, starting from the committed history @p committed
       * and the initial stress @p initial_stress, over a time increment
       * @p time_increment (s). With a relaxation time eta > 0 the update is
       * Duvaut-Lions viscoplastic: with r = dt/eta,
       *   sigma = (sigma_trial + r sigma_inviscid)/(1 + r),
       * and likewise for the plastic strains and the tangent, so that the
       * stress relaxes towards the inviscid return with time constant eta.
       * With eta = 0 the update is the inviscid return mapping.
       */
      MaterialResponse
      evaluate(const SymmetricTensor<2, 3> &strain,
               const MaterialPointState    &committed,
               const SymmetricTensor<2, 3> &initial_stress,
               const double                 time_increment = 0) const override;

      /** The return mapping's tangent is consistent. */
      bool
      has_consistent_tangent() const override
      {
        return true;
      }

      /** sigma_c of the hardening table at the state's plastic strain. */
      double
      compressive_strength(const MaterialPointState &state) const override
      {
        return sigma_c.value(state.equivalent_plastic_strain);
      }

      /** The relaxation time eta in s (0: rate independent). */
      double
      relaxation_time() const
      {
        return eta;
      }

      /** The yield function F(stress, eq. plastic strain) in Pa. */
      double
      yield_function(const SymmetricTensor<2, 3> &stress,
                     const double equivalent_plastic_strain) const;

      /** The elasticity. */
      const IsotropicElasticity &
      elasticity() const override
      {
        return elastic;
      }

      /** The cone. */
      const DruckerPragerCone &
      cone() const
      {
        return dp;
      }

      /** The hardening table of sigma_c. */
      const HardeningTable &
      hardening() const
      {
        return sigma_c;
      }

    private:
      /** The inviscid return mapping. */
      MaterialResponse
      evaluate_inviscid(const SymmetricTensor<2, 3> &strain,
                        const MaterialPointState    &committed,
                        const SymmetricTensor<2, 3> &initial_stress) const;

      /** Solve the scalar consistency condition on the cone for dlambda. */
      double
      solve_cone_multiplier(const double q_trial,
                            const double p_trial,
                            const double eq_plastic_strain) const;

      /** The consistency residual on the cone as a function of dlambda. */
      double
      cone_residual(const double dlambda,
                    const double q_trial,
                    const double p_trial,
                    const double eq_plastic_strain) const;

      /** Fill @p response for a return to the cone. */
      void
      return_to_cone(const SymmetricTensor<2, 3> &s_trial,
                     const double                 q_trial,
                     const double                 p_trial,
                     const MaterialPointState    &committed,
                     MaterialResponse            &response) const;

      /** Fill @p response for a return to the apex. */
      void
      return_to_apex(const SymmetricTensor<2, 3> &s_trial,
                     const double                 q_trial,
                     const double                 p_trial,
                     const MaterialPointState    &committed,
                     MaterialResponse            &response) const;

      IsotropicElasticity elastic;
      DruckerPragerCone   dp;
      HardeningTable      sigma_c;
      double              k_beta;
      double              k_psi;
      double              eta;
    };

  } // namespace material
} // namespace rockcut

#endif
