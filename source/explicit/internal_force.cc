#include <deal.II/fe/fe_values.h>

#include <rockcut/explicit/internal_force.h>
#include <rockcut/explicit/kinematics.h>
#include <rockcut/explicit/obstacle_motion.h>
#include <rockcut/material/elasticity.h>

#include <cmath>

namespace rockcut
{
  namespace explicit_dynamics
  {
    namespace
    {
      /** The deterministic start vector of the power iterations. */
      double
      start_value(const unsigned int i)
      {
        return std::sin(1.7 * i + 0.3) + 0.1;
      }

      /** Power iterations run on the reference configuration. */
      constexpr unsigned int initial_iterations = 200;

      /** sym(sum_a z_a (x) g_a) for the node vectors z and gradients g. */
      template <int dim>
      SymmetricTensor<2, dim>
      nodal_strain(const Tensor<1, dim> *z,
                   const Tensor<1, dim> *g,
                   const unsigned int    n)
      {
        Tensor<2, dim> gradient;
        for (unsigned int a = 0; a < n; ++a)
          gradient += outer_product(z[a], g[a]);
        return symmetrize(gradient);
      }
    } // namespace

    template <int dim>
    InternalForceOperator<dim>::InternalForceOperator(
      solver::FEModel<dim>        &model,
      const DofLayout<dim>        &layout,
      const LumpedMass<dim>       &mass,
      const material::RockLaw     &law,
      const SymmetricTensor<2, 3> &initial_stress,
      const ExplicitParameters    &parameters)
      : model(model)
      , layout(layout)
      , mass(mass)
      , law(law)
      , initial_stress(initial_stress)
      , parameters(parameters)
      , n_q(model.quadrature.size())
      , nodes(layout.nodes_per_cell)
    {
      const double K = law.elasticity().bulk_modulus();
      lame_mu        = law.elasticity().shear_modulus();
      lame_lambda    = K - 2 * lame_mu / 3;
      p_wave_speed   = std::sqrt((K + 4 * lame_mu / 3) / mass.density);

      const unsigned int n_cells = layout.cells().size();
      FEValues<dim>      values(model.mapping,
                           model.fe,
                           model.quadrature,
                           update_gradients | update_JxW_values);
      gradients.resize(n_cells * n_q * nodes);
      weights.resize(n_cells * n_q);
      strain.resize(n_cells * n_q);
      viscous_pressure.assign(n_cells * n_q, 0.0);
      eigenvector.resize(n_cells * nodes);
      eigenvalue.assign(n_cells, 0.0);
      state.assign(n_cells, CellState::active);
      release_start.assign(n_cells, 0.0);
      last_factor.assign(n_cells, 1.0);
      smallest_jacobian.assign(n_cells, 1.0);
      previous_factor.assign(n_cells, 1.0);
      for (unsigned int c = 0; c < n_cells; ++c)
        {
          const auto &cell = layout.cells()[c];
          // A cell removed before the run (a pre-cut groove) never acts.
          if (model.is_eroded(cell))
            state[c] = CellState::removed;
          values.reinit(cell);
          element_length.push_back(std::pow(cell->measure(), 1.0 / dim));
          for (const auto &point : model.history(cell))
            history.push_back(point.get());
          for (unsigned int q = 0; q < n_q; ++q)
            {
              weights[c * n_q + q] = values.JxW(q);
              for (unsigned int i = 0; i < layout.dofs_per_cell; ++i)
                if (layout.component_of_dof[i] == 0)
                  gradients[(c * n_q + q) * nodes + layout.node_of_dof[i]] =
                    values.shape_grad_component(i, q, 0);
            }
          reset_eigenvector(c);
          const std::vector<Tensor<1, dim>> g(
            &gradients[c * n_q * nodes], &gradients[(c + 1) * n_q * nodes]);
          const std::vector<double> dv(&weights[c * n_q],
                                       &weights[(c + 1) * n_q]);
          for (unsigned int k = 0; k < initial_iterations; ++k)
            advance_eigenvector(c, g, dv);
          reference_step.push_back(unscaled_time_step(c));
        }
    }

    template <int dim>
    void
    InternalForceOperator<dim>::reset_eigenvector(const unsigned int c)
    {
      for (unsigned int a = 0; a < nodes; ++a)
        for (unsigned int d = 0; d < dim; ++d)
          eigenvector[c * nodes + a][d] = start_value(a * dim + d);
    }

    template <int dim>
    void
    InternalForceOperator<dim>::advance_eigenvector(
      const unsigned int                 c,
      const std::vector<Tensor<1, dim>> &g,
      const std::vector<double>         &dv)
    {
      // The supported components stay zero: the element bound then holds
      // for the constrained problem and is tight where supports remove
      // the unconstrained element's highest mode.
      Tensor<1, dim>     *z     = &eigenvector[c * nodes];
      const unsigned int *local = layout.cell_dofs(c);
      for (unsigned int i = 0; i < layout.dofs_per_cell; ++i)
        if (layout.is_supported(local[i]))
          z[layout.node_of_dof[i]][layout.component_of_dof[i]] = 0;
      std::vector<Tensor<1, dim>> Kz(nodes);
      for (unsigned int q = 0; q < n_q; ++q)
        {
          const SymmetricTensor<2, dim> e =
            nodal_strain(z, &g[q * nodes], nodes);
          const SymmetricTensor<2, dim> s =
            lame_lambda * trace(e) * unit_symmetric_tensor<dim>() +
            2 * lame_mu * e;
          for (unsigned int a = 0; a < nodes; ++a)
            Kz[a] += (s * g[q * nodes + a]) * dv[q];
        }
      for (unsigned int i = 0; i < layout.dofs_per_cell; ++i)
        if (layout.is_supported(local[i]))
          Kz[layout.node_of_dof[i]][layout.component_of_dof[i]] = 0;
      // KMK = |M^-1 K z|_M^2, the squared norm of the next iterate.
      double zKz = 0, KMK = 0;
      for (unsigned int a = 0; a < nodes; ++a)
        {
          zKz += z[a] * Kz[a];
          KMK += Kz[a] * Kz[a] / mass.node_mass(c, a);
        }
      if (!(zKz > 0) || !std::isfinite(KMK))
        {
          // Restart from the start vector (e.g. after a rigid-body iterate).
          reset_eigenvector(c);
          return;
        }
      // w^T A^2 w / w^T A w with w = M^(1/2) z, A = M^(-1/2) K M^(-1/2):
      // between the Rayleigh quotient of w and the largest eigenvalue.
      eigenvalue[c]      = KMK / zKz;
      const double scale = 1 / std::sqrt(KMK);
      for (unsigned int a = 0; a < nodes; ++a)
        z[a] = Kz[a] * (scale / mass.node_mass(c, a));
    }

    template <int dim>
    double
    InternalForceOperator<dim>::unscaled_time_step(const unsigned int c) const
    {
      return eigenvalue[c] > 0 ? 2 / std::sqrt(eigenvalue[c]) :
                                 std::numeric_limits<double>::max();
    }

    template <int dim>
    double
    InternalForceOperator<dim>::cell_time_step(const unsigned int c) const
    {
      return unscaled_time_step(c) * std::sqrt(mass.scaling(c));
    }

    template <int dim>
    double
    InternalForceOperator<dim>::viscosity_factor(
      const double length,
      const double s,
      const double volumetric_rate) const
    {
      if (volumetric_rate >= 0)
        return 1;
      const double c = p_wave_speed / std::sqrt(s);
      const double Q =
        parameters.quadratic_viscosity * length * std::abs(volumetric_rate) +
        parameters.linear_viscosity * c;
      const double xi = Q / c;
      return std::sqrt(1 + xi * xi) - xi;
    }

    template <int dim>
    double
    InternalForceOperator<dim>::update_point(const unsigned int    c,
                                             const unsigned int    q,
                                             const Tensor<2, dim> &G,
                                             const double          correction,
                                             const double          dv_mid,
                                             const double          dt,
                                             const double          length,
                                             const double          s,
                                             OperatorTotals       &totals)
    {
      const unsigned int index     = c * n_q + q;
      StrainIncrement    increment = hughes_winget_increment<dim>(G);
      increment.strain += correction * unit_symmetric_tensor<3>();
      solver::PointHistory &point = *history[index];
      strain[index] =
        rotate(strain[index], increment.rotation) + increment.strain;
      if (!std::isfinite(strain[index].norm()))
        {
          totals.healthy = false;
          return 0;
        }
      rotate_history(point.committed, increment.rotation);
      const SymmetricTensor<2, 3> old_stress =
        rotate(point.stress, increment.rotation);
      const material::MaterialResponse response = law.evaluate_stress(
        strain[index], point.committed, initial_stress, dt, element_length[c]);
      // No iterations: the answer is committed at once.
      point.record(response);
      point.committed = response.state;
      if (point.plastic)
        ++totals.plastic_points;
      totals.max_relative_yield =
        std::max(totals.max_relative_yield, point.relative_yield_function);
      totals.internal_work +=
        0.5 * ((old_stress + response.stress) * increment.strain) * dv_mid;

      const double volumetric = trace(increment.strain);
      const double rate       = volumetric / dt;
      double       q_visc     = 0;
      if (rate < 0)
        q_visc =
          mass.density * s * length *
          (parameters.quadratic_viscosity * length * rate * rate -
           parameters.linear_viscosity * p_wave_speed / std::sqrt(s) * rate);
      viscous_pressure[index] = q_visc;
      totals.viscous_work -= q_visc * volumetric * dv_mid;
      return rate;
    }

    template <int dim>
    void
    InternalForceOperator<dim>::cell_forces(const unsigned int c,
                                            const VectorType  &u,
                                            const VectorType  &du,
                                            const double       dt,
                                            const CellMode     mode,
                                            Scratch           &scratch,
                                            OperatorTotals    &totals,
                                            VectorType        &force)
    {
      const unsigned int  n_dofs = layout.dofs_per_cell;
      const unsigned int *local  = layout.cell_dofs(c);
      const bool moving = mode == CellMode::update || mode == CellMode::release;
      const bool release =
        mode == CellMode::release || mode == CellMode::forces_only_release;
      for (unsigned int i = 0; i < n_dofs; ++i)
        {
          const unsigned int a = layout.node_of_dof[i];
          const unsigned int d = layout.component_of_dof[i];
          scratch.u[a][d]      = u.local_element(local[i]);
          scratch.du[a][d]     = moving ? du.local_element(local[i]) : 0.0;
        }
      const double s      = mass.scaling(c);
      const double length = p_wave_speed * unscaled_time_step(c);
      // A releasing cell carries its stress times the release factor.
      const double factor = release ? last_factor[c] : 1.0;
      double       rate   = 0;
      for (unsigned int a = 0; a < nodes; ++a)
        scratch.f[a] = Tensor<1, dim>();
      // The kinematics of every point first: the mean dilatation needs the
      // cell's mean volumetric increment before any stress is updated.
      double volume_mid = 0, dilatation_mid = 0, min_j = 1;
      for (unsigned int q = 0; q < n_q; ++q)
        {
          Tensor<2, dim> F = unit_symmetric_tensor<dim>(), H;
          for (unsigned int a = 0; a < nodes; ++a)
            {
              const Tensor<1, dim> &g = reference_gradient(c, q, a);
              F += outer_product(scratch.u[a], g);
              H += outer_product(scratch.du[a], g);
            }
          const Tensor<2, dim> F_mid = F - 0.5 * H;
          const double         J_mid = determinant(F_mid);
          min_j                      = std::min(min_j, determinant(F));
          scratch.ok[q] = determinant(F) > 0 && (!moving || J_mid > 0);
          if (!scratch.ok[q])
            {
              // A releasing cell is on its way out: it may turn inside
              // out without making the run unstable; it stops pushing.
              if (!release)
                totals.healthy = false;
              continue;
            }
          scratch.F[q]      = F;
          scratch.G[q]      = moving ? H * invert(F_mid) : Tensor<2, dim>();
          scratch.dv_mid[q] = J_mid * weights[c * n_q + q];
          volume_mid += scratch.dv_mid[q];
          dilatation_mid += trace(scratch.G[q]) * scratch.dv_mid[q];
        }
      if (mode == CellMode::update)
        smallest_jacobian[c] = min_j;
      const bool bbar = parameters.mean_dilatation && volume_mid > 0;
      if (bbar)
        dilatation_mid /= volume_mid;
      for (unsigned int q = 0; q < n_q; ++q)
        {
          if (!scratch.ok[q])
            continue;
          // B-bar (Hughes 1980): the volumetric part of the increment is
          // replaced by the cell's mean, shared by the three axes.
          const double correction =
            bbar ? (dilatation_mid - trace(scratch.G[q])) / 3 : 0.0;
          const double dv_mid = scratch.dv_mid[q];
          if (mode == CellMode::update)
            rate = std::min(
              rate,
              update_point(
                c, q, scratch.G[q], correction, dv_mid, dt, length, s, totals));
          else if (mode == CellMode::release)
            {
              // The law still answers the deformation (so a cell cut loose
              // does not push its nodes apart), its force scaled down.
              OperatorTotals point;
              update_point(
                c, q, scratch.G[q], correction, dv_mid, dt, length, s, point);
              const double mean = 0.5 * (previous_factor[c] + factor);
              totals.internal_work += mean * point.internal_work;
              totals.viscous_work += mean * point.viscous_work;
              totals.healthy = totals.healthy && point.healthy;
            }
          add_point_forces(c, q, factor, scratch);
        }
      if (bbar)
        add_mean_dilatation_forces(scratch);
      for (unsigned int i = 0; i < n_dofs; ++i)
        scratch.fe[i] =
          -scratch.f[layout.node_of_dof[i]][layout.component_of_dof[i]];
      layout.distribute(scratch.fe.data(), local, n_dofs, force);
      if (mode == CellMode::update && totals.healthy)
        {
          advance_eigenvector(c, scratch.g, scratch.dv);
          totals.stable_time_step =
            std::min(totals.stable_time_step,
                     cell_time_step(c) * viscosity_factor(length, s, rate));
        }
    }

    template <int dim>
    void
    InternalForceOperator<dim>::add_point_forces(const unsigned int c,
                                                 const unsigned int q,
                                                 const double       factor,
                                                 Scratch           &scratch)
    {
      const SymmetricTensor<2, 3> &stress = history[c * n_q + q]->stress;
      const double                 q_visc = viscous_pressure[c * n_q + q];
      SymmetricTensor<2, dim>      sigma = material::in_plane_part<dim>(stress);
      sigma -= q_visc * unit_symmetric_tensor<dim>();
      sigma *= factor;
      scratch.mean_stress[q]         = factor * (trace(stress) / 3 - q_visc);
      const Tensor<2, dim> F_inverse = invert(scratch.F[q]);
      scratch.dv[q] = determinant(scratch.F[q]) * weights[c * n_q + q];
      for (unsigned int a = 0; a < nodes; ++a)
        {
          scratch.g[q * nodes + a] = reference_gradient(c, q, a) * F_inverse;
          scratch.f[a] += (sigma * scratch.g[q * nodes + a]) * scratch.dv[q];
        }
    }

    template <int dim>
    void
    InternalForceOperator<dim>::add_mean_dilatation_forces(Scratch &scratch)
    {
      // The work of the mean stress on the replaced volumetric part of each
      // test function: f_a += sum_q dv_q p_q (g_bar_a - g_qa), with g_bar_a
      // the cell's volume-weighted mean gradient of node a.
      double volume = 0;
      for (unsigned int q = 0; q < n_q; ++q)
        if (scratch.ok[q])
          volume += scratch.dv[q];
      if (!(volume > 0))
        return;
      for (unsigned int a = 0; a < nodes; ++a)
        {
          Tensor<1, dim> g_bar;
          for (unsigned int q = 0; q < n_q; ++q)
            if (scratch.ok[q])
              g_bar += scratch.g[q * nodes + a] * scratch.dv[q];
          g_bar /= volume;
          for (unsigned int q = 0; q < n_q; ++q)
            if (scratch.ok[q])
              scratch.f[a] += scratch.mean_stress[q] * scratch.dv[q] *
                              (g_bar - scratch.g[q * nodes + a]);
        }
    }

    template <int dim>
    OperatorTotals
    InternalForceOperator<dim>::apply(const VectorType &u,
                                      const VectorType &du,
                                      const double      dt,
                                      const double      time,
                                      const bool        update_stress,
                                      VectorType       &force)
    {
      OperatorTotals totals;
      Scratch        scratch;
      scratch.u.resize(nodes);
      scratch.du.resize(nodes);
      scratch.f.resize(nodes);
      scratch.g.resize(n_q * nodes);
      scratch.dv.resize(n_q);
      scratch.dv_mid.resize(n_q);
      scratch.mean_stress.resize(n_q);
      scratch.ok.resize(n_q);
      scratch.F.resize(n_q);
      scratch.G.resize(n_q);
      scratch.fe.resize(layout.dofs_per_cell);
      for (unsigned int c = 0; c < layout.cells().size(); ++c)
        {
          if (state[c] == CellState::removed)
            continue;
          if (state[c] == CellState::active)
            {
              cell_forces(c,
                          u,
                          du,
                          dt,
                          update_stress ? CellMode::update :
                                          CellMode::forces_only,
                          scratch,
                          totals,
                          force);
              continue;
            }
          if (update_stress)
            {
              previous_factor[c] = last_factor[c];
              last_factor[c] =
                1 - smooth_ramp((time - release_start[c]) /
                                std::max(parameters.release_time, 1e-300));
            }
          if (last_factor[c] > 0)
            cell_forces(c,
                        u,
                        du,
                        dt,
                        update_stress ? CellMode::release :
                                        CellMode::forces_only_release,
                        scratch,
                        totals,
                        force);
        }
      return totals;
    }

    template <int dim>
    void
    InternalForceOperator<dim>::begin_release(const unsigned int c,
                                              const double       time)
    {
      if (state[c] != CellState::active)
        return;
      state[c]           = CellState::releasing;
      release_start[c]   = time;
      last_factor[c]     = parameters.release_time > 0 ? 1.0 : 0.0;
      previous_factor[c] = last_factor[c];
    }

    template <int dim>
    std::vector<char>
    InternalForceOperator<dim>::mass_flags() const
    {
      std::vector<char> flags(state.size());
      for (unsigned int c = 0; c < state.size(); ++c)
        flags[c] = carries_mass(c) ? 1 : 0;
      return flags;
    }

    template <int dim>
    unsigned int
    InternalForceOperator<dim>::finish_releases()
    {
      unsigned int finished = 0;
      for (unsigned int c = 0; c < layout.cells().size(); ++c)
        if (state[c] == CellState::releasing && !(last_factor[c] > 0))
          {
            state[c] = CellState::removed;
            ++finished;
          }
      return finished;
    }

    template <int dim>
    double
    InternalForceOperator<dim>::elastic_energy(const unsigned int c,
                                               const VectorType  &u) const
    {
      const double                K      = lame_lambda + 2 * lame_mu / 3;
      const unsigned int          n_dofs = layout.dofs_per_cell;
      std::vector<Tensor<1, dim>> ue(nodes);
      const unsigned int         *local = layout.cell_dofs(c);
      for (unsigned int i = 0; i < n_dofs; ++i)
        ue[layout.node_of_dof[i]][layout.component_of_dof[i]] =
          u.local_element(local[i]);
      double energy = 0;
      for (unsigned int q = 0; q < n_q; ++q)
        {
          Tensor<2, dim> F = unit_symmetric_tensor<dim>();
          for (unsigned int a = 0; a < nodes; ++a)
            F += outer_product(ue[a], reference_gradient(c, q, a));
          const solver::PointHistory &point = *history[c * n_q + q];
          const SymmetricTensor<2, 3> s     = point.stress - initial_stress;
          const SymmetricTensor<2, 3> e =
            deviator(s) / (2 * lame_mu) +
            trace(s) / (9 * K) * unit_symmetric_tensor<3>();
          const double intact = 1 - point.committed.damage.damage;
          energy += 0.5 * (s * e) / std::max(intact, 1e-12) * determinant(F) *
                    weights[c * n_q + q];
        }
      return energy;
    }

    template <int dim>
    double
    InternalForceOperator<dim>::mean_pressure(const unsigned int c) const
    {
      double sum = 0;
      for (unsigned int q = 0; q < n_q; ++q)
        sum += material::mean_pressure(history[c * n_q + q]->stress);
      return sum / n_q;
    }

    template class InternalForceOperator<2>;
    template class InternalForceOperator<3>;
  } // namespace explicit_dynamics
} // namespace rockcut
