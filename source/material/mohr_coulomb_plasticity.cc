#include <rockcut/material/mohr_coulomb_plasticity.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rockcut
{
  namespace material
  {
    namespace
    {
      /**
       * The root of a continuous function @p r that is positive at @p lo
       * and negative at @p hi, by the Illinois variant of regula falsi
       * (superlinear on the piecewise-linear residuals of tabular
       * hardening, and never leaving the bracket).
       */
      template <typename Function>
      double
      bracketed_root(const Function &r,
                     double          lo,
                     double          r_lo,
                     double          hi,
                     double          r_hi,
                     const double    tolerance)
      {
        int side = 0;
        for (unsigned int iteration = 0; iteration < 200; ++iteration)
          {
            const double x   = (lo * r_hi - hi * r_lo) / (r_hi - r_lo);
            const double r_x = r(x);
            if (std::abs(r_x) <= tolerance ||
                std::abs(hi - lo) <= 1e-15 * std::max(std::abs(hi), 1e-300))
              return x;
            if (r_x < 0)
              {
                hi   = x;
                r_hi = r_x;
                if (side == -1)
                  r_lo /= 2;
                side = -1;
              }
            else
              {
                lo   = x;
                r_lo = r_x;
                if (side == 1)
                  r_hi /= 2;
                side = 1;
              }
          }
        throw std::runtime_error(
          "Mohr-Coulomb return mapping did not converge in 200 iterations");
      }

      /**
       * The root beyond @p lo of a function that is positive at @p lo and
       * falls: the bracket is grown from the step @p step by doubling.
       */
      template <typename Function>
      double
      root_beyond(const Function &r,
                  double          lo,
                  double          r_lo,
                  double          step,
                  const double    tolerance)
      {
        step = std::max(step, 1e-300);
        for (unsigned int k = 0; k < 200; ++k, step *= 2)
          {
            const double hi   = lo + step;
            const double r_hi = r(hi);
            if (r_hi <= 0)
              return r_hi == 0 ?
                       hi :
                       bracketed_root(r, lo, r_lo, hi, r_hi, tolerance);
            lo   = hi;
            r_lo = r_hi;
          }
        throw std::runtime_error(
          "Mohr-Coulomb return mapping: the yield function does not fall "
          "with plastic flow (the strength softens faster than the "
          "elasticity allows)");
      }

      /** The flow direction of plane (i, j) of the potential. */
      Principal
      plane_flow(const unsigned int i,
                 const unsigned int j,
                 const double       sin_psi)
      {
        Principal n{0, 0, 0};
        n[i] = 1 + sin_psi;
        n[j] = -(1 - sin_psi);
        return n;
      }

      /** The mean of principal values. */
      double
      mean(const Principal &s)
      {
        return (s[0] + s[1] + s[2]) / 3;
      }
    } // namespace

    MohrCoulombPlasticity::MohrCoulombPlasticity(
      const IsotropicElasticity &elasticity,
      const StrengthModel       &strength,
      const double               relaxation_time)
      : elastic(elasticity)
      , strength_model(strength)
      , eta(relaxation_time)
    {}

    double
    MohrCoulombPlasticity::yield_function(const Principal &s,
                                          const Strength  &strength)
    {
      return (s[0] - s[2]) + (s[0] + s[2]) * strength.sin_phi -
             strength.sigma_c * (1 - strength.sin_phi);
    }

    double
    MohrCoulombPlasticity::compressive_strength(
      const MaterialPointState &state) const
    {
      // The committed softening fraction, at a pressure so high that the
      // plastic strain alone would not soften further.
      return strength_model
        .at(state.equivalent_plastic_strain, 1e300, state.softening)
        .sigma_c;
    }

    Principal
    MohrCoulombPlasticity::elastic_image(const Principal &n) const
    {
      const double G      = elastic.shear_modulus();
      const double lambda = elastic.bulk_modulus() - 2 * G / 3;
      const double tr     = n[0] + n[1] + n[2];
      return {lambda * tr + 2 * G * n[0],
              lambda * tr + 2 * G * n[1],
              lambda * tr + 2 * G * n[2]};
    }

    Principal
    MohrCoulombPlasticity::compliance_image(const Principal &v) const
    {
      const double m  = mean(v);
      const double G2 = 2 * elastic.shear_modulus();
      const double K3 = 3 * elastic.bulk_modulus();
      return {(v[0] - m) / G2 + m / K3,
              (v[1] - m) / G2 + m / K3,
              (v[2] - m) / G2 + m / K3};
    }

    MohrCoulombPlasticity::PrincipalReturn
    MohrCoulombPlasticity::return_to_planes(const Principal          &trial,
                                            const MaterialPointState &committed,
                                            const unsigned int edge) const
    {
      const double    kappa_0 = committed.equivalent_plastic_strain;
      const double    sin_psi = strength_model.sin_psi(kappa_0);
      const double    G       = elastic.shear_modulus();
      const Principal n_main  = plane_flow(0, 2, sin_psi);
      // On an edge the two multipliers differ by delta so that the two
      // equal principal stresses stay equal.
      const Principal n_second =
        edge == 1 ? plane_flow(1, 2, sin_psi) : plane_flow(0, 1, sin_psi);
      const double delta =
        edge == 1 ? (trial[0] - trial[1]) / (2 * G * (1 + sin_psi)) :
        edge == 2 ? (trial[1] - trial[2]) / (2 * G * (1 - sin_psi)) :
                    0.0;

      PrincipalReturn result;
      result.type      = edge == 0 ? ReturnType::cone : ReturnType::edge;
      const auto state = [&](const double total) {
        PrincipalReturn r = result;
        const double    a = edge == 0 ? total : (total + delta) / 2;
        const double    b = edge == 0 ? 0.0 : (total - delta) / 2;
        for (unsigned int i = 0; i < 3; ++i)
          r.plastic_strain_increment[i] = a * n_main[i] + b * n_second[i];
        const Principal image = elastic_image(r.plastic_strain_increment);
        for (unsigned int i = 0; i < 3; ++i)
          r.stress[i] = trial[i] - image[i];
        r.kappa = kappa_0 + (1 - sin_psi) * total;
        r.strength =
          strength_model.at(r.kappa,
                            -mean(r.stress),
                            committed.softening,
                            committed.band_factor);
        return r;
      };
      const auto residual = [&](const double total) {
        const PrincipalReturn r = state(total);
        return yield_function(r.stress, r.strength);
      };

      const double scale = std::max({std::abs(trial[0]),
                                     std::abs(trial[2]),
                                     strength_model.table().initial_value(),
                                     1.0});
      const double lo    = delta;
      const double r_lo  = residual(lo);
      if (r_lo <= 0)
        {
          result       = state(lo);
          result.valid = edge == 0;
          return result;
        }
      const double slope = 4 * G + 4 * elastic.bulk_modulus();
      result =
        state(root_beyond(residual, lo, r_lo, r_lo / slope, 1e-12 * scale));
      const double tolerance = 1e-10 * scale;
      result.valid =
        edge == 0 ? (result.stress[0] >= result.stress[1] - tolerance &&
                     result.stress[1] >= result.stress[2] - tolerance) :
        edge == 1 ? result.stress[1] >= result.stress[2] - tolerance :
                    result.stress[0] >= result.stress[1] - tolerance;
      return result;
    }

    MohrCoulombPlasticity::PrincipalReturn
    MohrCoulombPlasticity::return_to_apex(
      const Principal          &trial,
      const MaterialPointState &committed) const
    {
      const double kappa_0 = committed.equivalent_plastic_strain;
      const double sin_psi = strength_model.sin_psi(kappa_0);
      const double K       = elastic.bulk_modulus();
      const double m_trial = mean(trial);
      // Each unit of total multiplier dilates by 2 sin(psi); near a
      // critical state (psi -> 0) the conversion is bounded.
      const double per_volume = (1 - sin_psi) / (2 * std::max(sin_psi, 0.05));
      PrincipalReturn result;
      result.type        = ReturnType::apex;
      const auto at_apex = [&](const double s) {
        PrincipalReturn r = result;
        r.stress          = {s, s, s};
        r.kappa           = kappa_0 + per_volume * (m_trial - s) / K;
        r.strength        = strength_model.at(r.kappa,
                                              -s,
                                              committed.softening,
                                              committed.band_factor);
        const Principal gap{trial[0] - s, trial[1] - s, trial[2] - s};
        r.plastic_strain_increment = compliance_image(gap);
        return r;
      };
      // g(s) = F at the hydrostatic state s, as a function of the distance
      // x = m_trial - s the mean stress falls back.
      const auto residual = [&](const double x) {
        const PrincipalReturn r = at_apex(m_trial - x);
        return yield_function(r.stress, r.strength);
      };
      const double r_0 = residual(0);
      if (m_trial <= 0 || r_0 <= 0)
        return at_apex(m_trial);
      const double r_hi  = residual(m_trial);
      const double scale = std::max(
        {std::abs(m_trial), strength_model.table().initial_value(), 1.0});
      if (r_hi >= 0)
        return at_apex(0.0);
      return at_apex(
        m_trial -
        bracketed_root(residual, 0.0, r_0, m_trial, r_hi, 1e-12 * scale));
    }

    MohrCoulombPlasticity::PrincipalReturn
    MohrCoulombPlasticity::principal_return(
      const Principal          &trial,
      const MaterialPointState &committed) const
    {
      const PrincipalReturn main = return_to_planes(trial, committed, 0);
      if (main.valid)
        return main;
      const double tolerance =
        1e-10 * std::max({std::abs(trial[0]), std::abs(trial[2]), 1.0});
      const bool compression = main.stress[1] > main.stress[0] + tolerance;
      const bool extension   = main.stress[2] > main.stress[1] + tolerance;
      if (compression != extension)
        {
          const PrincipalReturn edge =
            return_to_planes(trial, committed, compression ? 1 : 2);
          if (edge.valid)
            return edge;
        }
      return return_to_apex(trial, committed);
    }

    MaterialResponse
    MohrCoulombPlasticity::evaluate_inviscid(
      const SymmetricTensor<2, 3> &strain,
      const MaterialPointState    &committed,
      const SymmetricTensor<2, 3> &initial_stress) const
    {
      MaterialResponse response;
      response.state = committed;
      response.stress =
        initial_stress + elastic.stress(strain - committed.plastic_strain);
      response.tangent                   = elastic.stiffness();
      const std::array<double, 3> values = eigenvalues(response.stress);
      const Principal             trial{values[0], values[1], values[2]};
      const Strength              strength =
        strength_model.at(committed.equivalent_plastic_strain,
                          -mean(trial),
                          committed.softening,
                          committed.band_factor);
      response.yield_stress   = strength.sigma_c;
      response.yield_function = yield_function(trial, strength);
      const double scale      = std::max(
        {std::abs(trial[0]), std::abs(trial[2]), strength.sigma_c, 1.0});
      if (response.yield_function <= 1e-12 * scale)
        return response;

      const auto axes =
        eigenvectors(response.stress, SymmetricTensorEigenvectorMethod::jacobi);
      const Principal       sorted{axes[0].first, axes[1].first, axes[2].first};
      const PrincipalReturn r = principal_return(sorted, committed);
      response.stress         = 0;
      for (unsigned int i = 0; i < 3; ++i)
        {
          const SymmetricTensor<2, 3> projector =
            symmetrize(outer_product(axes[i].second, axes[i].second));
          response.stress += r.stress[i] * projector;
          response.state.plastic_strain +=
            r.plastic_strain_increment[i] * projector;
        }
      response.state.equivalent_plastic_strain = r.kappa;
      response.state.softening                 = r.strength.softening;
      response.return_type                     = r.type;
      response.yield_stress                    = r.strength.sigma_c;
      response.yield_function = yield_function(r.stress, r.strength);
      return response;
    }

    MaterialResponse
    MohrCoulombPlasticity::evaluate(const SymmetricTensor<2, 3> &strain,
                                    const MaterialPointState    &committed,
                                    const SymmetricTensor<2, 3> &initial_stress,
                                    const double time_increment) const
    {
      const MaterialResponse inviscid =
        evaluate_inviscid(strain, committed, initial_stress);
      if (eta == 0 || inviscid.return_type == ReturnType::elastic)
        return inviscid;
      MaterialResponse            viscous = duvaut_lions_blend(inviscid,
                                                    strain,
                                                    initial_stress,
                                                    elastic,
                                                    committed,
                                                    time_increment,
                                                    eta);
      const std::array<double, 3> values  = eigenvalues(viscous.stress);
      const Strength              strength =
        strength_model.at(viscous.state.equivalent_plastic_strain,
                          -(values[0] + values[1] + values[2]) / 3,
                          viscous.state.softening,
                          viscous.state.band_factor);
      viscous.yield_stress = strength.sigma_c;
      viscous.yield_function =
        yield_function({values[0], values[1], values[2]}, strength);
      return viscous;
    }
  } // namespace material
} // namespace rockcut
