#include <rockcut/material/drucker_prager_plasticity.h>

#include <cmath>
#include <stdexcept>

namespace rockcut
{
  namespace material
  {
    DruckerPragerPlasticity::DruckerPragerPlasticity(
      const IsotropicElasticity &elasticity,
      const DruckerPragerCone   &cone,
      const HardeningTable      &sigma_c_table,
      const double               relaxation_time)
      : elastic(elasticity)
      , dp(cone)
      , sigma_c(sigma_c_table)
      , k_beta(1 - cone.tan_beta / 3)
      , k_psi(1 - cone.tan_psi / 3)
      , eta(relaxation_time)
    {}

    double
    DruckerPragerPlasticity::yield_function(
      const SymmetricTensor<2, 3> &stress,
      const double                 equivalent_plastic_strain) const
    {
      return von_mises_stress(stress) - mean_pressure(stress) * dp.tan_beta -
             k_beta * sigma_c.value(equivalent_plastic_strain);
    }

    double
    DruckerPragerPlasticity::cone_residual(const double dlambda,
                                           const double q_trial,
                                           const double p_trial,
                                           const double eq_plastic_strain) const
    {
      const double G = elastic.shear_modulus();
      const double K = elastic.bulk_modulus();
      return q_trial - 3 * G * dlambda -
             (p_trial + K * dp.tan_psi * dlambda) * dp.tan_beta -
             k_beta * sigma_c.value(eq_plastic_strain + k_psi * dlambda);
    }

    double
    DruckerPragerPlasticity::solve_cone_multiplier(
      const double q_trial,
      const double p_trial,
      const double eq_plastic_strain) const
    {
      // The residual is piecewise linear and decreasing in dlambda, so
      // Newton's method lands on the root of the current segment and ends
      // after at most one step per segment crossed.
      const double G     = elastic.shear_modulus();
      const double K     = elastic.bulk_modulus();
      const double scale = std::max(q_trial, k_beta * sigma_c.initial_value());
      double       dlambda = 0;
      for (unsigned int iteration = 0; iteration < 100; ++iteration)
        {
          const double r =
            cone_residual(dlambda, q_trial, p_trial, eq_plastic_strain);
          if (std::abs(r) <= 1e-13 * scale)
            return dlambda;
          const double H = sigma_c.slope(eq_plastic_strain + k_psi * dlambda);
          const double derivative =
            -3 * G - K * dp.tan_psi * dp.tan_beta - k_beta * k_psi * H;
          if (!(derivative < 0))
            throw std::runtime_error(
              "Drucker-Prager return: the hardening table softens faster "
              "than the elastic stiffness allows (snap-back at a material "
              "point); make the softening branch of 'Material/Hardening/"
              "Table' less steep");
          dlambda = std::max(0.0, dlambda - r / derivative);
        }
      throw std::runtime_error(
        "Drucker-Prager return mapping did not converge in 100 iterations");
    }

    MaterialResponse
    DruckerPragerPlasticity::evaluate(
      const SymmetricTensor<2, 3> &strain,
      const MaterialPointState    &committed,
      const SymmetricTensor<2, 3> &initial_stress,
      const double                 time_increment) const
    {
      MaterialResponse inviscid =
        evaluate_inviscid(strain, committed, initial_stress);
      if (eta == 0 || inviscid.return_type == ReturnType::elastic)
        return inviscid;
      MaterialResponse viscous = duvaut_lions_blend(inviscid,
                                                    strain,
                                                    initial_stress,
                                                    elastic,
                                                    committed,
                                                    time_increment,
                                                    eta);
      viscous.yield_stress =
        sigma_c.value(viscous.state.equivalent_plastic_strain);
      // The overstress: the yield function is positive while relaxing.
      viscous.yield_function =
        yield_function(viscous.stress, viscous.state.equivalent_plastic_strain);
      return viscous;
    }

    MaterialResponse
    DruckerPragerPlasticity::evaluate_inviscid(
      const SymmetricTensor<2, 3> &strain,
      const MaterialPointState    &committed,
      const SymmetricTensor<2, 3> &initial_stress) const
    {
      MaterialResponse            response;
      const SymmetricTensor<2, 3> trial_stress =
        initial_stress + elastic.stress(strain - committed.plastic_strain);
      const double q_trial = von_mises_stress(trial_stress);
      const double p_trial = mean_pressure(trial_stress);
      const double eps_bar = committed.equivalent_plastic_strain;

      response.state        = committed;
      response.yield_stress = sigma_c.value(eps_bar);
      const double f_trial =
        q_trial - p_trial * dp.tan_beta - k_beta * response.yield_stress;
      const double tolerance =
        1e-12 * std::max({q_trial, std::abs(p_trial), response.yield_stress});

      if (f_trial <= tolerance)
        {
          response.stress         = trial_stress;
          response.tangent        = elastic.stiffness();
          response.return_type    = ReturnType::elastic;
          response.yield_function = f_trial;
          return response;
        }

      const SymmetricTensor<2, 3> s_trial = deviator(trial_stress);
      // With a frictional cone the return can overshoot the apex: that
      // happens when the deviator is exhausted before consistency holds.
      const double dlambda_apex = q_trial / (3 * elastic.shear_modulus());
      if (dp.tan_beta > 0 &&
          cone_residual(dlambda_apex, q_trial, p_trial, eps_bar) > 0)
        return_to_apex(s_trial, q_trial, p_trial, committed, response);
      else
        return_to_cone(s_trial, q_trial, p_trial, committed, response);

      response.yield_stress =
        sigma_c.value(response.state.equivalent_plastic_strain);
      response.yield_function =
        yield_function(response.stress,
                       response.state.equivalent_plastic_strain);
      return response;
    }

    void
    DruckerPragerPlasticity::return_to_cone(
      const SymmetricTensor<2, 3> &s_trial,
      const double                 q_trial,
      const double                 p_trial,
      const MaterialPointState    &committed,
      MaterialResponse            &response) const
    {
      const double G       = elastic.shear_modulus();
      const double K       = elastic.bulk_modulus();
      const double eps_bar = committed.equivalent_plastic_strain;
      const double dlambda = solve_cone_multiplier(q_trial, p_trial, eps_bar);
      const double eps_bar_new = eps_bar + k_psi * dlambda;
      const double H           = sigma_c.slope(eps_bar_new);

      const SymmetricTensor<2, 3> I      = unit_symmetric_tensor<3>();
      const SymmetricTensor<2, 3> N      = s_trial / s_trial.norm();
      const double                factor = 1 - 3 * G * dlambda / q_trial;
      const double                p_new  = p_trial + K * dp.tan_psi * dlambda;

      response.stress      = factor * s_trial - p_new * I;
      response.return_type = ReturnType::cone;
      response.state.plastic_strain =
        committed.plastic_strain +
        dlambda * (1.5 * s_trial / q_trial + dp.tan_psi / 3 * I);
      response.state.equivalent_plastic_strain = eps_bar_new;

      // Consistent tangent; see doc/material.md for the derivation.
      const double sqrt6 = std::sqrt(6.0);
      const double A =
        3 * G + K * dp.tan_psi * dp.tan_beta + k_beta * k_psi * H;
      const SymmetricTensor<2, 3> dlambda_dstrain =
        (sqrt6 * G * N + K * dp.tan_beta * I) / A;
      response.tangent = factor * 2 * G * deviatoric_projector() +
                         (6 * G * G * dlambda / q_trial) * outer_product(N, N) -
                         outer_product(sqrt6 * G * N, dlambda_dstrain) +
                         K * outer_product(I, I) -
                         K * dp.tan_psi * outer_product(I, dlambda_dstrain);
    }

    void
    DruckerPragerPlasticity::return_to_apex(
      const SymmetricTensor<2, 3> &s_trial,
      const double                 q_trial,
      const double                 p_trial,
      const MaterialPointState    &committed,
      MaterialResponse            &response) const
    {
      const double G       = elastic.shear_modulus();
      const double K       = elastic.bulk_modulus();
      const double dlambda = q_trial / (3 * G);
      const double eps_bar_new =
        committed.equivalent_plastic_strain + k_psi * dlambda;
      const double p_new = -k_beta * sigma_c.value(eps_bar_new) / dp.tan_beta;
      const double H     = sigma_c.slope(eps_bar_new);

      const SymmetricTensor<2, 3> I = unit_symmetric_tensor<3>();
      response.stress               = -p_new * I;
      response.return_type          = ReturnType::apex;
      response.state.plastic_strain = committed.plastic_strain +
                                      s_trial / (2 * G) +
                                      (p_new - p_trial) / (3 * K) * I;
      response.state.equivalent_plastic_strain = eps_bar_new;

      // sigma = -p_new(eps_bar(q_trial)) I, so only the hardening couples
      // the stress to the strain: d sigma = k_beta k_psi H/(3 G tan beta)
      // I (x) d q_trial, with d q_trial = sqrt6 G N : d eps.
      if (s_trial.norm() > 0)
        {
          const SymmetricTensor<2, 3> N = s_trial / s_trial.norm();
          response.tangent =
            (k_beta * k_psi * H * std::sqrt(6.0) / (3 * dp.tan_beta)) *
            outer_product(I, N);
        }
      else
        response.tangent = 0;
    }
  } // namespace material
} // namespace rockcut
