// The mean-dilatation (B-bar) treatment of the volumetric strain of a
// cell, against the volumetric locking of low-order elements under
// isochoric plastic flow.
#ifndef rockcut_solver_mean_dilatation_h
#define rockcut_solver_mean_dilatation_h

#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/fe_values_extractors.h>

#include <vector>

namespace rockcut
{
  namespace solver
  {
    using namespace dealii;

    /**
     * The B-bar method of Hughes (1980) with the mean dilatation: at every
     * quadrature point of a cell the volumetric part of the strain (and of
     * each test function's strain) is replaced by its cell mean,
     *   eps_bar = eps + (theta_mean - theta_q)/3 1,
     * with theta = div u, in the 3D strain (so in plane strain the
     * out-of-plane component takes its share). A Q1 cell then carries one
     * volumetric constraint instead of one per point and does not lock
     * when the plastic flow becomes isochoric (a critical state). The
     * residual and tangent use the same operator, so the method is
     * consistent (the patch test holds: a linear field is unchanged).
     */
    template <int dim>
    class MeanDilatation
    {
    public:
      /**
       * Compute the means for the cell @p values was reinitialised on, and
       * the displacement's divergences @p divergences at its points.
       */
      void
      reinit(const FEValues<dim>       &values,
             const std::vector<double> &divergences)
      {
        const FEValuesExtractors::Vector u(0);
        const unsigned int               n_q    = values.n_quadrature_points;
        const unsigned int               n_dofs = values.dofs_per_cell;
        double                           volume = 0;
        mean_divergence                         = 0;
        point_divergence.assign(n_q, 0);
        shape_divergence.resize(n_dofs * n_q);
        mean_shape_divergence.assign(n_dofs, 0);
        for (unsigned int q = 0; q < n_q; ++q)
          {
            const double JxW = values.JxW(q);
            volume += JxW;
            point_divergence[q] = divergences[q];
            mean_divergence += divergences[q] * JxW;
            for (unsigned int i = 0; i < n_dofs; ++i)
              {
                const double d                = values[u].divergence(i, q);
                shape_divergence[i * n_q + q] = d;
                mean_shape_divergence[i] += d * JxW;
              }
          }
        mean_divergence /= volume;
        for (double &d : mean_shape_divergence)
          d /= volume;
        n_points = n_q;
      }

      /** (theta_mean - theta_q)/3, added to each normal strain at q. */
      double
      strain_correction(const unsigned int q) const
      {
        return (mean_divergence - point_divergence[q]) / 3;
      }

      /** The same for the strain of test function @p i at q. */
      double
      test_correction(const unsigned int i, const unsigned int q) const
      {
        return (mean_shape_divergence[i] - shape_divergence[i * n_points + q]) /
               3;
      }

    private:
      unsigned int        n_points        = 0;
      double              mean_divergence = 0;
      std::vector<double> point_divergence;
      std::vector<double> shape_divergence;
      std::vector<double> mean_shape_divergence;
    };
  } // namespace solver
} // namespace rockcut

#endif
