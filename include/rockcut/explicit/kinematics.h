// Kinematics of the updated-Lagrangian explicit step: the Hughes-Winget
// incremental rotation and strain, and the rotation of the history.
#ifndef rockcut_explicit_kinematics_h
#define rockcut_explicit_kinematics_h

#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/base/tensor.h>

#include <rockcut/material/drucker_prager_plasticity.h>

namespace rockcut
{
  namespace explicit_dynamics
  {
    using namespace dealii;

    /** The strain increment and the incremental rotation of one step. */
    struct StrainIncrement
    {
      /** The symmetric part of the incremental displacement gradient. */
      SymmetricTensor<2, 3> strain;
      /** The incremental rotation R (orthogonal). */
      Tensor<2, 3> rotation;
    };

    /**
     * The Hughes-Winget (1980) increment for the displacement increment's
     * gradient @p G with respect to the midpoint configuration
     * x_{n+1/2}: strain sym(G), and with the spin increment W = skew(G)
     * the rotation R = (I - W/2)^{-1} (I + W/2), exactly orthogonal. A 2D
     * gradient is embedded in 3D (plane strain: no out-of-plane part).
     * Rotating a tensor state by R and adding the strain increment is a
     * second-order accurate integration of the Jaumann rate.
     */
    template <int dim>
    StrainIncrement
    hughes_winget_increment(const Tensor<2, dim> &G);

    /** R s R^T for a symmetric tensor s. */
    SymmetricTensor<2, 3>
    rotate(const SymmetricTensor<2, 3> &s, const Tensor<2, 3> &R);

    /**
     * Rotate the tensors of a quadrature point's history by @p R (R x R^T):
     * so far the plastic strain; the scalar variables are invariant. Every
     * tensor field the rock law adds to MaterialPointState must be rotated
     * here.
     */
    void
    rotate_history(material::MaterialPointState &state, const Tensor<2, 3> &R);
  } // namespace explicit_dynamics
} // namespace rockcut

#endif
