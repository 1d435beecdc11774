#include <deal.II/lac/lapack_full_matrix.h>
#include <deal.II/lac/vector.h>

#include <rockcut/discrepancy/score_test.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace rockcut
{
  namespace discrepancy
  {
    double
    sum_of_squares(const std::vector<double> &v)
    {
      return std::inner_product(v.begin(), v.end(), v.begin(), 0.0);
    }

    std::vector<double>
    least_squares_coefficients(const Columns             &columns,
                               const std::vector<double> &v)
    {
      const unsigned int n = columns.size();
      if (n == 0)
        return {};
      // Normal equations of the columns scaled to unit length (so that
      // parameters of very different units do not look degenerate),
      // through the SVD pseudo-inverse: the columns are few (parameters),
      // the rows many (observations).
      std::vector<double> norms(n);
      for (unsigned int i = 0; i < n; ++i)
        norms[i] = std::sqrt(sum_of_squares(columns[i]));
      dealii::LAPACKFullMatrix<double> normal(n, n);
      dealii::Vector<double>           rhs(n);
      for (unsigned int i = 0; i < n; ++i)
        {
          if (norms[i] == 0)
            {
              normal(i, i) = 1;
              continue;
            }
          rhs(i) =
            std::inner_product(v.begin(), v.end(), columns[i].begin(), 0.0) /
            norms[i];
          for (unsigned int j = 0; j < n; ++j)
            if (norms[j] > 0)
              normal(i, j) = std::inner_product(columns[i].begin(),
                                                columns[i].end(),
                                                columns[j].begin(),
                                                0.0) /
                             (norms[i] * norms[j]);
        }
      normal.compute_inverse_svd(1e-12);
      dealii::Vector<double> b(n);
      normal.vmult(b, rhs);
      std::vector<double> coefficients(n, 0.0);
      for (unsigned int i = 0; i < n; ++i)
        if (norms[i] > 0)
          coefficients[i] = b(i) / norms[i];
      return coefficients;
    }

    std::vector<double>
    project_out(const Columns &columns, const std::vector<double> &v)
    {
      const std::vector<double> b = least_squares_coefficients(columns, v);
      std::vector<double>       projected = v;
      for (unsigned int j = 0; j < b.size(); ++j)
        for (unsigned int i = 0; i < v.size(); ++i)
          projected[i] -= b[j] * columns[j][i];
      return projected;
    }

    ScoreResult
    score_test(const std::vector<double> &residual,
               const Columns             &base,
               const std::vector<double> &candidate)
    {
      ScoreResult result;
      result.sensitivity = std::sqrt(sum_of_squares(candidate));
      if (result.sensitivity == 0)
        return result;
      const std::vector<double> b = least_squares_coefficients(base, candidate);
      std::vector<double>       projected = candidate;
      for (unsigned int j = 0; j < b.size(); ++j)
        {
          for (unsigned int i = 0; i < candidate.size(); ++i)
            projected[i] -= b[j] * base[j][i];
          result.alias_weights.push_back(
            b[j] * std::sqrt(sum_of_squares(base[j])) / result.sensitivity);
        }
      const double norm         = std::sqrt(sum_of_squares(projected));
      result.unaliased_fraction = norm / result.sensitivity;
      if (norm == 0)
        return result;
      result.z = std::inner_product(projected.begin(),
                                    projected.end(),
                                    residual.begin(),
                                    0.0) /
                 norm;
      result.p_value = 1 - normal_cdf(result.z);
      return result;
    }

    double
    normal_cdf(const double x)
    {
      return 0.5 * std::erfc(-x / std::sqrt(2.0));
    }

    double
    normal_quantile(const double p)
    {
      if (!(p > 0 && p < 1))
        throw std::invalid_argument("normal_quantile needs 0 < p < 1");
      // Newton on the cdf from a logistic start; the cdf is smooth and
      // monotone, so a few steps reach machine precision.
      double x = std::log(p / (1 - p)) / 1.702;
      for (unsigned int k = 0; k < 100; ++k)
        {
          const double density = std::exp(-0.5 * x * x) / std::sqrt(2 * M_PI);
          const double step = (normal_cdf(x) - p) / std::max(density, 1e-300);
          x -= std::clamp(step, -1.0, 1.0);
          if (std::abs(step) < 1e-14 * std::max(1.0, std::abs(x)))
            break;
        }
      return x;
    }

    double
    chi2_upper_quantile(const double alpha, const unsigned int dof)
    {
      if (dof == 0)
        return 0;
      if (dof == 1)
        {
          const double z = normal_quantile(1 - alpha / 2);
          return z * z;
        }
      const double k = dof;
      const double z = normal_quantile(1 - alpha);
      const double c = 1 - 2 / (9 * k) + z * std::sqrt(2 / (9 * k));
      return k * c * c * c;
    }

    std::vector<unsigned int>
    holm_significant(const std::vector<double> &p_values, const double alpha)
    {
      std::vector<unsigned int> order(p_values.size());
      std::iota(order.begin(), order.end(), 0u);
      std::stable_sort(order.begin(),
                       order.end(),
                       [&](const unsigned int a, const unsigned int b) {
                         return p_values[a] < p_values[b];
                       });
      std::vector<unsigned int> significant;
      const unsigned int        m = p_values.size();
      for (unsigned int i = 0; i < m; ++i)
        {
          if (p_values[order[i]] > alpha / (m - i))
            break;
          significant.push_back(order[i]);
        }
      return significant;
    }
  } // namespace discrepancy
} // namespace rockcut
