#include <rockcut/material/rock_law.h>

namespace rockcut
{
  namespace material
  {
    RockLaw::RockLaw(const DruckerPragerPlasticity &plasticity)
      : plastic(plasticity)
    {}

    RockLaw::RockLaw(const DruckerPragerPlasticity &plasticity,
                     const DamageModel             &damage)
      : plastic(plasticity)
      , damage_model(damage)
    {}

    MaterialResponse
    RockLaw::damaged_response(const SymmetricTensor<2, 3> &strain,
                              const MaterialPointState    &committed,
                              const SymmetricTensor<2, 3> &initial_stress,
                              const double                 time_increment,
                              const double                 element_length) const
    {
      MaterialResponse response =
        plastic.evaluate(strain, committed, initial_stress, time_increment);
      response.state.damage = committed.damage;
      if (!damage_model.enabled())
        return response;
      response.state.damage =
        damage_model.update(committed.damage,
                            response.stress,
                            response.state.plastic_strain,
                            response.state.equivalent_plastic_strain,
                            element_length,
                            time_increment);
      const double intact = 1 - response.state.damage.damage;
      response.stress *= intact;
      response.tangent *= intact;
      return response;
    }

    MaterialResponse
    RockLaw::evaluate(const SymmetricTensor<2, 3> &strain,
                      const MaterialPointState    &committed,
                      const SymmetricTensor<2, 3> &initial_stress,
                      const double                 time_increment,
                      const double                 element_length) const
    {
      MaterialResponse response = damaged_response(
        strain, committed, initial_stress, time_increment, element_length);
      // Differentiate the whole update wherever damage has started, so that
      // the tangent does not switch form from one iterate to the next.
      if (damage_model.enabled() &&
          (response.state.damage.initiated || response.state.damage.damage > 0))
        response.tangent = damaged_tangent(strain,
                                           committed,
                                           initial_stress,
                                           time_increment,
                                           element_length,
                                           response.stress);
      return response;
    }

    MaterialResponse
    RockLaw::evaluate_stress(const SymmetricTensor<2, 3> &strain,
                             const MaterialPointState    &committed,
                             const SymmetricTensor<2, 3> &initial_stress,
                             const double                 time_increment,
                             const double                 element_length) const
    {
      MaterialResponse response = damaged_response(
        strain, committed, initial_stress, time_increment, element_length);
      response.tangent = 0;
      return response;
    }

    SymmetricTensor<4, 3>
    RockLaw::damaged_tangent(const SymmetricTensor<2, 3> &strain,
                             const MaterialPointState    &committed,
                             const SymmetricTensor<2, 3> &initial_stress,
                             const double                 time_increment,
                             const double                 element_length,
                             const SymmetricTensor<2, 3> &stress) const
    {
      // One-sided differences of the whole update (plastic return and
      // damage) in each independent strain component, each taken in the
      // direction of the component's sign. A mirror image of the point
      // (which flips the signs of the shear components across the mirror)
      // then gets the mirror image of this tangent, so Newton keeps a
      // symmetric problem's iterates symmetric: forward differences
      // everywhere differ between mirrored points by O(h).
      const double          h_size = 1e-9 + 1e-7 * strain.norm();
      SymmetricTensor<4, 3> tangent;
      for (unsigned int k = 0; k < 3; ++k)
        for (unsigned int l = k; l < 3; ++l)
          {
            const double          h = strain[k][l] < 0 ? -h_size : h_size;
            SymmetricTensor<2, 3> perturbed = strain;
            perturbed[k][l] += h;
            const SymmetricTensor<2, 3> perturbed_stress =
              damaged_response(perturbed,
                               committed,
                               initial_stress,
                               time_increment,
                               element_length)
                .stress;
            // A symmetric perturbation of an off-diagonal component moves
            // eps_kl and eps_lk together.
            const double                scale = k == l ? h : 2 * h;
            const SymmetricTensor<2, 3> column =
              (perturbed_stress - stress) / scale;
            for (unsigned int i = 0; i < 3; ++i)
              for (unsigned int j = i; j < 3; ++j)
                tangent[i][j][k][l] = column[i][j];
          }
      return tangent;
    }
  } // namespace material
} // namespace rockcut
