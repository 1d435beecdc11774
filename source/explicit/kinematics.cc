#include <rockcut/explicit/kinematics.h>

namespace rockcut
{
  namespace explicit_dynamics
  {
    template <int dim>
    StrainIncrement
    hughes_winget_increment(const Tensor<2, dim> &G)
    {
      StrainIncrement increment;
      Tensor<2, 3>    half_spin;
      for (unsigned int i = 0; i < dim; ++i)
        for (unsigned int j = 0; j < dim; ++j)
          {
            if (j >= i)
              increment.strain[i][j] = 0.5 * (G[i][j] + G[j][i]);
            half_spin[i][j] = 0.25 * (G[i][j] - G[j][i]);
          }
      const Tensor<2, 3> identity = unit_symmetric_tensor<3>();
      increment.rotation =
        invert(identity - half_spin) * (identity + half_spin);
      return increment;
    }

    SymmetricTensor<2, 3>
    rotate(const SymmetricTensor<2, 3> &s, const Tensor<2, 3> &R)
    {
      const Tensor<2, 3>    rotated = R * Tensor<2, 3>(s) * transpose(R);
      SymmetricTensor<2, 3> result;
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = i; j < 3; ++j)
          result[i][j] = 0.5 * (rotated[i][j] + rotated[j][i]);
      return result;
    }

    void
    rotate_history(material::MaterialPointState &state, const Tensor<2, 3> &R)
    {
      state.plastic_strain = rotate(state.plastic_strain, R);
    }

    template StrainIncrement
    hughes_winget_increment<2>(const Tensor<2, 2> &);
    template StrainIncrement
    hughes_winget_increment<3>(const Tensor<2, 3> &);
  } // namespace explicit_dynamics
} // namespace rockcut
