#include <rockcut/material/rock_law.h>

namespace rockcut
{
  namespace material
  {
    RockLaw::RockLaw(std::shared_ptr<const PlasticityModel> plasticity,
                     const DamageModel                     &damage)
      : plastic(std::move(plasticity))
      , damage_model(damage)
    {}

    MaterialResponse
    RockLaw::response(const SymmetricTensor<2, 3> &strain,
                      const MaterialPointState    &committed,
                      const SymmetricTensor<2, 3> &initial_stress,
                      const double                 time_increment,
                      const double                 element_length) const
    {
      MaterialResponse result =
        plastic->evaluate(strain, committed, initial_stress, time_increment);
      result.state.damage = committed.damage;
      if (!damage_model.enabled())
        return result;
      result.state.damage = damage_model.update(committed.damage,
                                                result.stress,
                                                result.state.plastic_strain -
                                                  committed.plastic_strain,
                                                element_length,
                                                time_increment);
      result.stress =
        DamageModel::degrade(result.stress, result.state.damage.damage);
      return result;
    }

    MaterialResponse
    RockLaw::evaluate(const SymmetricTensor<2, 3> &strain,
                      const MaterialPointState    &committed,
                      const SymmetricTensor<2, 3> &initial_stress,
                      const double                 time_increment,
                      const double                 element_length) const
    {
      MaterialResponse result = response(
        strain, committed, initial_stress, time_increment, element_length);
      const bool yields_without_tangent =
        !plastic->has_consistent_tangent() &&
        result.return_type != ReturnType::elastic;
      // Differentiate the whole update wherever damage acts, so that the
      // tangent does not switch form from one iterate to the next.
      if (yields_without_tangent || result.state.damage.damage > 0)
        result.tangent = difference_tangent(strain,
                                            committed,
                                            initial_stress,
                                            time_increment,
                                            element_length,
                                            result.stress);
      return result;
    }

    MaterialResponse
    RockLaw::evaluate_stress(const SymmetricTensor<2, 3> &strain,
                             const MaterialPointState    &committed,
                             const SymmetricTensor<2, 3> &initial_stress,
                             const double                 time_increment,
                             const double                 element_length) const
    {
      MaterialResponse result = response(
        strain, committed, initial_stress, time_increment, element_length);
      result.tangent = 0;
      return result;
    }

    SymmetricTensor<4, 3>
    RockLaw::difference_tangent(const SymmetricTensor<2, 3> &strain,
                                const MaterialPointState    &committed,
                                const SymmetricTensor<2, 3> &initial_stress,
                                const double                 time_increment,
                                const double                 element_length,
                                const SymmetricTensor<2, 3> &stress) const
    {
      // One-sided differences in each independent strain component, each
      // taken in the direction of the component's sign: a mirror image of
      // the point (which flips the signs of the shear components across
      // the mirror) then gets the mirror image of this tangent, so Newton
      // keeps a symmetric problem's iterates symmetric.
      const double          h_size = 1e-9 + 1e-7 * strain.norm();
      SymmetricTensor<4, 3> tangent;
      for (unsigned int k = 0; k < 3; ++k)
        for (unsigned int l = k; l < 3; ++l)
          {
            const double          h = strain[k][l] < 0 ? -h_size : h_size;
            SymmetricTensor<2, 3> perturbed = strain;
            perturbed[k][l] += h;
            const SymmetricTensor<2, 3> perturbed_stress =
              response(perturbed,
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
