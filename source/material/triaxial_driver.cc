#include <rockcut/material/triaxial_driver.h>

#include <cmath>
#include <stdexcept>

namespace rockcut
{
  namespace material
  {
    TriaxialDriver::TriaxialDriver(const RockLaw &law,
                                   const double   element_length)
      : law(law)
      , element_length(element_length)
    {}

    namespace
    {
      TriaxialPoint
      make_point(const SymmetricTensor<2, 3> &strain,
                 const MaterialResponse      &response)
      {
        TriaxialPoint p;
        p.axial_strain      = -strain[0][0];
        p.lateral_strain    = -strain[1][1];
        p.volumetric_strain = -trace(strain);
        p.axial_stress      = -response.stress[0][0];
        p.lateral_stress    = -response.stress[1][1];
        p.deviatoric_stress = p.axial_stress - p.lateral_stress;
        p.state             = response.state;
        p.return_type       = response.return_type;
        return p;
      }
    } // namespace

    bool
    TriaxialDriver::advance(const double           axial_strain,
                            const double           confinement,
                            SymmetricTensor<2, 3> &strain,
                            MaterialPointState    &committed,
                            MaterialResponse      &response) const
    {
      const SymmetricTensor<2, 3> initial_stress =
        -confinement * unit_symmetric_tensor<3>();
      strain[0][0] = -axial_strain;
      // Newton on the lateral strain x = eps_22 = eps_33 so that
      // sigma_22 = -confinement.
      for (unsigned int iteration = 0;; ++iteration)
        {
          response =
            law.evaluate(strain, committed, initial_stress, 0, element_length);
          const double residual = response.stress[1][1] + confinement;
          if (std::abs(residual) <= 1e-12 * std::max(confinement, 1e6))
            break;
          const double slope =
            response.tangent[1][1][1][1] + response.tangent[1][1][2][2];
          if (iteration == 400 || !std::isfinite(residual) || slope <= 0)
            return false;
          strain[1][1] -= residual / slope;
          strain[2][2] = strain[1][1];
        }
      committed = response.state;
      return true;
    }

    std::vector<TriaxialPoint>
    TriaxialDriver::run(const double       confinement,
                        const double       max_axial_strain,
                        const unsigned int n_steps) const
    {
      const SymmetricTensor<2, 3> initial_stress =
        -confinement * unit_symmetric_tensor<3>();
      MaterialPointState         committed;
      SymmetricTensor<2, 3>      strain;
      std::vector<TriaxialPoint> path;
      path.push_back(make_point(
        strain,
        law.evaluate(strain, committed, initial_stress, 0, element_length)));

      for (unsigned int step = 1; step <= n_steps; ++step)
        {
          const double     from   = -strain[0][0];
          const double     target = max_axial_strain * step / n_steps;
          MaterialResponse response;
          // Where the lateral Newton fails (steep softening), the step is
          // split into 2, 4, ... equal substeps.
          for (unsigned int pieces = 1;; pieces *= 2)
            {
              if (pieces > 1024)
                throw std::runtime_error(
                  "triaxial driver: the lateral stress did not converge at "
                  "axial strain " +
                  std::to_string(target) + " and confinement " +
                  std::to_string(confinement / 1e6) +
                  " MPa even in 1024 substeps: the point snaps back (its "
                  "strength falls faster than it unloads elastically); end "
                  "the test earlier ('Triaxial test/Maximum axial strain') "
                  "or spread the softening ('Material/Softening/Softening "
                  "strain', a larger 'Characteristic length' for a crack "
                  "band)");
              SymmetricTensor<2, 3> trial_strain    = strain;
              MaterialPointState    trial_committed = committed;
              bool                  ok              = true;
              for (unsigned int k = 1; k <= pieces && ok; ++k)
                ok = advance(from + (target - from) * k / pieces,
                             confinement,
                             trial_strain,
                             trial_committed,
                             response);
              if (ok)
                {
                  strain    = trial_strain;
                  committed = trial_committed;
                  break;
                }
            }
          path.push_back(make_point(strain, response));
        }
      return path;
    }
  } // namespace material
} // namespace rockcut
