#include <deal.II/lac/lapack_full_matrix.h>
#include <deal.II/lac/vector.h>

#include <rockcut/discrepancy/least_squares.h>

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>

namespace rockcut
{
  namespace discrepancy
  {
    double
    FitResult::chi2_per_dof() const
    {
      const int dof =
        static_cast<int>(residual.size()) - static_cast<int>(fitted.size());
      return dof > 0 ? chi2 / dof : std::nan("");
    }

    std::vector<double>
    weighted_residual(const ParametricModel     &model,
                      const std::vector<double> &prediction)
    {
      const auto         &observations = model.observations();
      std::vector<double> r(observations.size());
      for (unsigned int i = 0; i < r.size(); ++i)
        r[i] = (observations[i].value - prediction[i]) / observations[i].sigma;
      return r;
    }

    namespace
    {
      /** The step of parameter @p p at @p value: backward at the bound. */
      double
      signed_step(const ModelParameter &p, const double value)
      {
        return value + p.step <= p.upper ? p.step : -p.step;
      }
    } // namespace

    namespace
    {
      /** The parameter sets of forward differences in @p indices. */
      std::vector<std::vector<double>>
      shifted_sets(const ParametricModel           &model,
                   const std::vector<double>       &values,
                   const std::vector<unsigned int> &indices)
      {
        std::vector<std::vector<double>> sets;
        for (const unsigned int j : indices)
          {
            std::vector<double> shifted = values;
            shifted[j] += signed_step(model.parameters()[j], values[j]);
            sets.push_back(shifted);
          }
        return sets;
      }

      /**
       * Weighted difference quotients from the predictions of the shifted
       * sets, which start at @p predictions[first].
       */
      Columns
      difference_quotients(const ParametricModel                  &model,
                           const std::vector<double>              &values,
                           const std::vector<unsigned int>        &indices,
                           const std::vector<double>              &base,
                           const std::vector<std::vector<double>> &predictions,
                           const unsigned int                      first)
      {
        const auto &observations = model.observations();
        Columns     columns;
        for (unsigned int c = 0; c < indices.size(); ++c)
          {
            const double h =
              signed_step(model.parameters()[indices[c]], values[indices[c]]);
            std::vector<double> column(observations.size());
            for (unsigned int i = 0; i < column.size(); ++i)
              column[i] = (predictions[first + c][i] - base[i]) /
                          (h * observations[i].sigma);
            columns.push_back(column);
          }
        return columns;
      }
    } // namespace

    Columns
    weighted_sensitivities(const ParametricModel           &model,
                           const std::vector<double>       &values,
                           const std::vector<unsigned int> &indices,
                           const std::vector<double>       &base_prediction)
    {
      return difference_quotients(model,
                                  values,
                                  indices,
                                  base_prediction,
                                  model.predict(
                                    shifted_sets(model, values, indices)),
                                  0);
    }

    namespace
    {
      /**
       * The Ceres cost of a fit in scaled variables x = p/scale: residual
       * (model - data)/sigma, Jacobian by the model's parallel forward
       * differences.
       */
      class WeightedMisfit : public ceres::DynamicCostFunction
      {
      public:
        WeightedMisfit(const ParametricModel           &model,
                       const std::vector<double>       &start,
                       const std::vector<unsigned int> &fitted,
                       const std::vector<double>       &scales)
          : model(model)
          , start(start)
          , fitted(fitted)
          , scales(scales)
        {
          AddParameterBlock(fitted.size());
          SetNumResiduals(model.observations().size());
        }

        /** The full parameter vector of scaled variables @p x. */
        std::vector<double>
        full(const double *x) const
        {
          std::vector<double> values = start;
          for (unsigned int c = 0; c < fitted.size(); ++c)
            values[fitted[c]] = x[c] * scales[c];
          return values;
        }

        bool
        Evaluate(double const *const *x,
                 double              *residuals,
                 double             **jacobians) const override
        {
          // The residual and (if asked) the Jacobian's runs go to the model
          // in one batch, which balances them better over the ranks.
          const std::vector<double> values = full(x[0]);
          const bool jacobian = jacobians != nullptr && jacobians[0] != nullptr;
          std::vector<std::vector<double>> sets = {values};
          if (jacobian)
            for (const auto &set : shifted_sets(model, values, fitted))
              sets.push_back(set);
          const auto                predictions = model.predict(sets);
          const std::vector<double> r =
            weighted_residual(model, predictions[0]);
          for (unsigned int i = 0; i < r.size(); ++i)
            residuals[i] = -r[i];
          if (jacobian)
            {
              const Columns columns = difference_quotients(
                model, values, fitted, predictions[0], predictions, 1);
              for (unsigned int i = 0; i < r.size(); ++i)
                for (unsigned int c = 0; c < fitted.size(); ++c)
                  jacobians[0][i * fitted.size() + c] =
                    columns[c][i] * scales[c];
            }
          for (unsigned int i = 0; i < r.size(); ++i)
            if (!std::isfinite(residuals[i]))
              return false;
          return true;
        }

      private:
        const ParametricModel          &model;
        const std::vector<double>       start;
        const std::vector<unsigned int> fitted;
        const std::vector<double>       scales;
      };

      /**
       * Standard errors sqrt(diag (J^T J)^-1) of weighted columns, inverted
       * with the columns scaled to unit length; a parameter the data do not
       * determine (a zero column) gets an infinite error.
       */
      std::vector<double>
      standard_errors(const Columns &columns)
      {
        const unsigned int  n = columns.size();
        std::vector<double> norms(n), errors(n, HUGE_VAL);
        for (unsigned int i = 0; i < n; ++i)
          norms[i] = std::sqrt(sum_of_squares(columns[i]));
        if (n == 0)
          return errors;
        dealii::LAPACKFullMatrix<double> normal(n, n);
        for (unsigned int i = 0; i < n; ++i)
          for (unsigned int j = 0; j < n; ++j)
            {
              if (norms[i] == 0 || norms[j] == 0)
                {
                  normal(i, j) = i == j ? 1 : 0;
                  continue;
                }
              double s = 0;
              for (unsigned int k = 0; k < columns[i].size(); ++k)
                s += columns[i][k] * columns[j][k];
              normal(i, j) = s / (norms[i] * norms[j]);
            }
        normal.compute_inverse_svd(1e-14);
        // After the SVD the matrix applies its inverse; its entries are not
        // the inverse's, so take the diagonal through vmult.
        dealii::Vector<double> unit(n), column(n);
        for (unsigned int i = 0; i < n; ++i)
          {
            unit    = 0;
            unit(i) = 1;
            normal.vmult(column, unit);
            if (norms[i] > 0)
              errors[i] = std::sqrt(std::max(column(i), 0.0)) / norms[i];
          }
        return errors;
      }
    } // namespace

    FitResult
    fit(const ParametricModel           &model,
        const std::vector<double>       &start,
        const std::vector<unsigned int> &fitted,
        const unsigned int               max_iterations,
        const double                     tolerance)
    {
      const auto         &parameters = model.parameters();
      std::vector<double> scales, x;
      for (const unsigned int j : fitted)
        {
          const ModelParameter &p = parameters[j];
          scales.push_back(std::max({std::abs(start[j]), 10 * p.step, 1e-300}));
          x.push_back(start[j] / scales.back());
        }
      FitResult result;
      result.fitted = fitted;
      if (!fitted.empty())
        {
          ceres::Problem::Options problem_options;
          problem_options.cost_function_ownership =
            ceres::DO_NOT_TAKE_OWNERSHIP;
          ceres::Problem problem(problem_options);
          WeightedMisfit misfit(model, start, fitted, scales);
          problem.AddResidualBlock(&misfit, nullptr, x.data());
          for (unsigned int c = 0; c < fitted.size(); ++c)
            {
              const ModelParameter &p = parameters[fitted[c]];
              problem.SetParameterLowerBound(x.data(), c, p.lower / scales[c]);
              problem.SetParameterUpperBound(x.data(), c, p.upper / scales[c]);
            }
          ceres::Solver::Options options;
          options.linear_solver_type           = ceres::DENSE_QR;
          options.max_num_iterations           = max_iterations;
          options.function_tolerance           = tolerance;
          options.gradient_tolerance           = 1e-3 * tolerance;
          options.parameter_tolerance          = tolerance;
          options.minimizer_progress_to_stdout = false;
          options.logging_type                 = ceres::SILENT;
          ceres::Solver::Summary summary;
          ceres::Solve(options, &problem, &summary);
          result.converged  = summary.termination_type == ceres::CONVERGENCE;
          result.iterations = summary.iterations.size();
          result.values     = misfit.full(x.data());
        }
      else
        {
          result.values    = start;
          result.converged = true;
        }
      const std::vector<double> prediction = model.predict({result.values})[0];
      result.residual = weighted_residual(model, prediction);
      result.chi2     = sum_of_squares(result.residual);
      result.jacobian =
        weighted_sensitivities(model, result.values, fitted, prediction);
      result.errors = standard_errors(result.jacobian);
      return result;
    }
  } // namespace discrepancy
} // namespace rockcut
