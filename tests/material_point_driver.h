// A mixed-control material-point driver for the tests: some strain
// components prescribed, the others solved for by Newton's method so that
// their stresses take prescribed values (plane strain, simple shear under a
// normal stress, ...).
#ifndef rockcut_tests_material_point_driver_h
#define rockcut_tests_material_point_driver_h

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <rockcut/material/rock_law.h>

#include <array>
#include <stdexcept>
#include <utility>
#include <vector>

namespace rockcut_tests
{
  using namespace dealii;

  /** The six independent components (i, j), i <= j. */
  inline const std::array<std::pair<unsigned int, unsigned int>, 6> &
  components()
  {
    static const std::array<std::pair<unsigned int, unsigned int>, 6> c = {
      {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}}};
    return c;
  }

  /** One state of a mixed path. */
  struct MixedPoint
  {
    SymmetricTensor<2, 3>               strain;
    rockcut::material::MaterialResponse response;
  };

  /**
   * Drives @p law from the initial stress @p initial_stress: each step sets
   * the strain components not in @p stress_controlled to the step's strain
   * and solves the others so that their stresses equal the step's stress.
   */
  class MixedDriver
  {
  public:
    MixedDriver(const rockcut::material::RockLaw &law,
                const SymmetricTensor<2, 3>      &initial_stress,
                const std::array<bool, 6>        &stress_controlled,
                const double                      element_length   = 0.15e-3,
                const rockcut::material::MaterialPointState &start = {})
      : law(law)
      , initial_stress(initial_stress)
      , controlled(stress_controlled)
      , element_length(element_length)
      , committed(start)
    {
      point.response = law.evaluate(
        point.strain, committed, initial_stress, 0, element_length);
    }

    /**
     * Move in @p n equal increments to the strain @p strain (its stress-
     * controlled components ignored) with the stress-controlled components
     * at @p stress; returns the states reached.
     */
    std::vector<MixedPoint>
    run(const SymmetricTensor<2, 3> &strain,
        const SymmetricTensor<2, 3> &stress,
        const unsigned int           n)
    {
      std::vector<MixedPoint>     path{point};
      const SymmetricTensor<2, 3> start = point.strain;
      for (unsigned int k = 1; k <= n; ++k)
        {
          SymmetricTensor<2, 3> target =
            start + (strain - start) * (double(k) / n);
          advance(target, stress);
          path.push_back(point);
        }
      return path;
    }

  private:
    void
    advance(const SymmetricTensor<2, 3> &target,
            const SymmetricTensor<2, 3> &stress)
    {
      SymmetricTensor<2, 3> e = point.strain;
      for (unsigned int c = 0; c < 6; ++c)
        if (!controlled[c])
          e[components()[c].first][components()[c].second] =
            target[components()[c].first][components()[c].second];
      std::vector<unsigned int> unknown;
      for (unsigned int c = 0; c < 6; ++c)
        if (controlled[c])
          unknown.push_back(c);
      rockcut::material::MaterialResponse r;
      for (unsigned int iteration = 0;; ++iteration)
        {
          r = law.evaluate(e, committed, initial_stress, 0, element_length);
          Vector<double> residual(unknown.size());
          double         norm = 0;
          for (unsigned int a = 0; a < unknown.size(); ++a)
            {
              const auto [i, j] = components()[unknown[a]];
              residual[a]       = r.stress[i][j] - stress[i][j];
              norm              = std::max(norm, std::abs(residual[a]));
            }
          if (norm <= 1e-6)
            break;
          if (iteration == 100)
            throw std::runtime_error("mixed driver: no convergence");
          FullMatrix<double> jacobian(unknown.size(), unknown.size());
          for (unsigned int a = 0; a < unknown.size(); ++a)
            for (unsigned int b = 0; b < unknown.size(); ++b)
              {
                const auto [i, j] = components()[unknown[a]];
                const auto [k, l] = components()[unknown[b]];
                // Moving a symmetric tensor's (k, l) entry moves (l, k) too.
                jacobian(a, b) = r.tangent[i][j][k][l] * (k == l ? 1 : 2);
              }
          jacobian.gauss_jordan();
          Vector<double> update(unknown.size());
          jacobian.vmult(update, residual);
          for (unsigned int a = 0; a < unknown.size(); ++a)
            {
              const auto [i, j] = components()[unknown[a]];
              e[i][j] -= update[a];
            }
        }
      committed      = r.state;
      point.strain   = e;
      point.response = r;
    }

    const rockcut::material::RockLaw     &law;
    SymmetricTensor<2, 3>                 initial_stress;
    std::array<bool, 6>                   controlled;
    double                                element_length;
    rockcut::material::MaterialPointState committed;
    MixedPoint                            point;
  };

  /**
   * Simple shear of @p law (eps_xy to @p shear in @p n increments) under
   * sigma_yy = -p with eps_xx = eps_zz = 0, from the state @p start, in a
   * cell of 0.15 mm.
   */
  inline std::vector<MixedPoint>
  simple_shear(const rockcut::material::RockLaw            &law,
               const rockcut::material::MaterialPointState &start,
               const double                                 p,
               const double                                 shear,
               const unsigned int                           n)
  {
    MixedDriver           driver(law,
                       -p * unit_symmetric_tensor<3>(),
                       {false, true, false, false, false, false},
                       0.15e-3,
                       start);
    SymmetricTensor<2, 3> strain, stress;
    strain[0][1] = shear;
    stress[1][1] = -p;
    return driver.run(strain, stress, n);
  }
} // namespace rockcut_tests

#endif
