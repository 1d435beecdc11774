#include <rockcut/material/plasticity_model.h>

namespace rockcut
{
  namespace material
  {
    MaterialResponse
    duvaut_lions_blend(const MaterialResponse      &inviscid,
                       const SymmetricTensor<2, 3> &strain,
                       const SymmetricTensor<2, 3> &initial_stress,
                       const IsotropicElasticity   &elastic,
                       const MaterialPointState    &committed,
                       const double                 time_increment,
                       const double                 relaxation_time)
    {
      const SymmetricTensor<2, 3> trial_stress =
        initial_stress + elastic.stress(strain - committed.plastic_strain);
      const double     r       = time_increment / relaxation_time;
      const double     w       = r / (1 + r);
      MaterialResponse viscous = inviscid;
      viscous.stress           = (1 - w) * trial_stress + w * inviscid.stress;
      viscous.tangent = (1 - w) * elastic.stiffness() + w * inviscid.tangent;
      viscous.state.plastic_strain =
        (1 - w) * committed.plastic_strain + w * inviscid.state.plastic_strain;
      viscous.state.equivalent_plastic_strain =
        (1 - w) * committed.equivalent_plastic_strain +
        w * inviscid.state.equivalent_plastic_strain;
      viscous.state.softening =
        (1 - w) * committed.softening + w * inviscid.state.softening;
      return viscous;
    }
  } // namespace material
} // namespace rockcut
