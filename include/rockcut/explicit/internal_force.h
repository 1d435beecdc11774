// The spatial operator of the explicit engine: the stress update at the
// quadrature points (objective, Hughes-Winget) and the internal forces on
// the current configuration, with the bulk viscosity and the stable time
// step of each cell.
#ifndef rockcut_explicit_internal_force_h
#define rockcut_explicit_internal_force_h

#include <rockcut/explicit/dof_layout.h>
#include <rockcut/explicit/explicit_parameters.h>
#include <rockcut/explicit/lumped_mass.h>
#include <rockcut/material/rock_law.h>

#include <vector>

namespace rockcut
{
  namespace explicit_dynamics
  {
    /** What one pass of the operator produced on this rank. */
    struct OperatorTotals
    {
      /** Stress work of the step, int (sigma_n + sigma_{n+1})/2 : de dv, J. */
      double internal_work = 0;
      /** Work of the bulk viscosity, -int q tr(de) dv >= 0, J. */
      double viscous_work = 0;
      /** The smallest stable time step of the surviving cells, s. */
      double stable_time_step = std::numeric_limits<double>::max();
      /** Points on the yield surface. */
      unsigned int plastic_points = 0;
      /** Largest yield function over yield stress. */
      double max_relative_yield = -1;
      /** Whether every value was finite and every cell kept J > 0. */
      bool healthy = true;
    };

    /**
     * The internal forces f_a = int sigma . grad_x N_a dv of an updated-
     * Lagrangian formulation. Gradients are taken on the current
     * configuration through F = I + grad_X u, with the reference gradients
     * and weights of each owned cell stored once (FEModel's Q_k element and
     * Gauss rule). A stress update takes the displacement increment du of
     * the step, its gradient G with respect to the midpoint configuration,
     * the Hughes-Winget rotation R and strain increment sym(G)
     * (kinematics.h); it rotates each point's total strain and history by
     * R, adds the increment and calls the rock law with that strain (the
     * law is small-strain and total-strain based: sigma = sigma_0 +
     * C:(eps - eps_p) before plasticity, so rotating eps and eps_p rotates
     * the stress: a Jaumann-rate update). The initial stress sigma_0 must
     * be isotropic (the geostatic -p I), which rotation leaves unchanged.
     * The history is committed at every step, so Erosion sees the current
     * state. A bulk viscosity q (LS-DYNA form) is added to the pressure of
     * compressing cells. Each cell also does one power iteration for the
     * largest eigenvalue of its lumped mass and elastic stiffness on the
     * current shape, warm-started from the last step, which gives its
     * stable time step 2/omega_e.
     */
    template <int dim>
    class InternalForceOperator
    {
    public:
      /**
       * Set up for the owned cells of @p layout on @p model with the rock
       * law and the initial stress; runs the power iterations of the
       * reference configuration to convergence.
       */
      InternalForceOperator(solver::FEModel<dim>        &model,
                            const DofLayout<dim>        &layout,
                            const LumpedMass<dim>       &mass,
                            const material::RockLaw     &law,
                            const SymmetricTensor<2, 3> &initial_stress,
                            const ExplicitParameters    &parameters);

      /**
       * Add -f_int at the displacement @p u (ghosted) to @p force (local
       * entries, not compressed). With @p update_stress the stresses are
       * first updated for the increment @p du (ghosted) over @p dt and the
       * cells' eigenvalue estimates advance; otherwise the stored stresses
       * are used (after a removal).
       */
      OperatorTotals
      apply(const VectorType &u,
            const VectorType &du,
            const double      dt,
            const double      time,
            const bool        update_stress,
            VectorType       &force);

      /**
       * Start releasing eroded cell @p c at time @p time: from now on its
       * force (the rock law's stress) is scaled by 1 - r((t - time)/T), r
       * the smooth ramp and T 'Release time' (at once with T = 0).
       */
      void
      begin_release(const unsigned int c, const double time);

      /**
       * Mark the released cells whose factor has reached 0 as removed;
       * returns how many (this rank). Their mass must then be removed.
       */
      unsigned int
      finish_releases();

      /** Whether owned cell @p c still carries mass (not removed). */
      bool
      carries_mass(const unsigned int c) const
      {
        return state[c] != CellState::removed;
      }

      /** Per owned cell: whether it carries mass, for LumpedMass. */
      std::vector<char>
      mass_flags() const;

      /**
       * The stable time step of owned cell @p c without bulk viscosity, s
       * (its mass scaling included).
       */
      double
      cell_time_step(const unsigned int c) const;

      /** The stable time step of cell @p c without mass scaling, s. */
      double
      unscaled_time_step(const unsigned int c) const;

      /**
       * The elastic energy of the stress change from the initial state in
       * owned cell @p c, sum over its points of (sigma - sigma_0) : C^-1 :
       * (sigma - sigma_0) / (2 (1 - D)) dv, at displacement @p u, J.
       */
      double
      elastic_energy(const unsigned int c, const VectorType &u) const;

      /**
       * The smallest Jacobian det F over the points of owned cell @p c at
       * its last stress update, capped at 1 (1 before the first).
       */
      double
      min_jacobian(const unsigned int c) const
      {
        return smallest_jacobian[c];
      }

      /**
       * The stable step of owned cell @p c from its current shape (the
       * largest eigenvalue of its element stiffness over its unscaled
       * mass) over the one of its reference shape: how far distortion has
       * shrunk the cell's time step.
       */
      double
      time_step_ratio(const unsigned int c) const
      {
        return unscaled_time_step(c) / reference_step[c];
      }

      /**
       * The mean over the points of owned cell @p c of the mean pressure
       * -tr(sigma)/3 of their stored total stress, Pa.
       */
      double
      mean_pressure(const unsigned int c) const;

      /** The P-wave speed sqrt((K + 4G/3)/rho) without scaling, m/s. */
      double
      wave_speed() const
      {
        return p_wave_speed;
      }

    private:
      /** What a cell does: follow the law, release its stress, or nothing. */
      enum class CellState : char
      {
        active,
        releasing,
        removed
      };

      /** How cell_forces() treats a cell. */
      enum class CellMode
      {
        /** Update the stress for the increment, then the forces. */
        update,
        /** The forces of the stored stress at the current shape. */
        forces_only,
        /** A releasing cell over an increment (its work is booked). */
        release,
        /** A releasing cell without an increment. */
        forces_only_release
      };

      /** Work arrays of the cell loop. */
      struct Scratch
      {
        std::vector<Tensor<1, dim>> u, du, f, g;
        std::vector<double>         dv, dv_mid, mean_stress, fe;
        std::vector<char>           ok;
        std::vector<Tensor<2, dim>> F, G;
      };

      /** Add -f_int of owned cell @p c to @p force. */
      void
      cell_forces(const unsigned int c,
                  const VectorType  &u,
                  const VectorType  &du,
                  const double       dt,
                  const CellMode     mode,
                  Scratch           &scratch,
                  OperatorTotals    &totals,
                  VectorType        &force);

      /**
       * Add the forces of the stress of point @p q of cell @p c (times the
       * release @p factor) at the current shape scratch.F[q] to scratch.f;
       * sets the point's current gradients, volume and mean stress.
       */
      void
      add_point_forces(const unsigned int c,
                       const unsigned int q,
                       const double       factor,
                       Scratch           &scratch);

      /**
       * Add the mean-dilatation (B-bar) part of the cell's forces, from the
       * points' mean stresses and gradients that add_point_forces() set.
       */
      void
      add_mean_dilatation_forces(Scratch &scratch);

      /**
       * Update the stress of point @p q of cell @p c for the increment
       * gradient @p G, its volumetric part corrected by @p correction on
       * each axis (mean dilatation), over @p dt (midpoint volume @p dv_mid) and
       * set its bulk viscosity from the cell's length @p length and scaling @p
       * s; returns the volumetric strain rate.
       */
      double
      update_point(const unsigned int    c,
                   const unsigned int    q,
                   const Tensor<2, dim> &G,
                   const double          correction,
                   const double          dv_mid,
                   const double          dt,
                   const double          length,
                   const double          s,
                   OperatorTotals       &totals);

      /** The bulk-viscosity reduction of a cell's stable step. */
      double
      viscosity_factor(const double length,
                       const double s,
                       const double volumetric_rate) const;

      /** Set the power iterate of cell @p c to the start vector. */
      void
      reset_eigenvector(const unsigned int c);

      /** One power iteration step on cell @p c with current gradients. */
      void
      advance_eigenvector(const unsigned int                 c,
                          const std::vector<Tensor<1, dim>> &gradients,
                          const std::vector<double>         &dv);

      /** The reference gradient of node @p a at point @p q of cell @p c. */
      const Tensor<1, dim> &
      reference_gradient(const unsigned int c,
                         const unsigned int q,
                         const unsigned int a) const
      {
        return gradients[(c * n_q + q) * nodes + a];
      }

      solver::FEModel<dim>               &model;
      const DofLayout<dim>               &layout;
      const LumpedMass<dim>              &mass;
      const material::RockLaw            &law;
      SymmetricTensor<2, 3>               initial_stress;
      ExplicitParameters                  parameters;
      unsigned int                        n_q;
      unsigned int                        nodes;
      double                              lame_lambda, lame_mu;
      double                              p_wave_speed;
      std::vector<Tensor<1, dim>>         gradients;
      std::vector<double>                 weights;
      std::vector<double>                 element_length;
      std::vector<solver::PointHistory *> history;
      std::vector<SymmetricTensor<2, 3>>  strain;
      std::vector<double>                 viscous_pressure;
      std::vector<CellState>              state;
      std::vector<double>                 release_start;
      std::vector<double>                 last_factor;
      std::vector<double>                 previous_factor;
      std::vector<double>                 smallest_jacobian;
      /** Each cell's unscaled stable step in its reference shape, s. */
      std::vector<double> reference_step;
      /** The power iterate of each cell, one vector per node. */
      std::vector<Tensor<1, dim>> eigenvector;
      std::vector<double>         eigenvalue;
    };
  } // namespace explicit_dynamics
} // namespace rockcut

#endif
