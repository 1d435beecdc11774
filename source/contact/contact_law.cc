#include <rockcut/contact/contact_law.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rockcut
{
  namespace contact
  {
    namespace
    {
      template <int dim>
      Tensor<1, dim>
      nodal_vector(const ContactNode<dim>              &node,
                   const TrilinosWrappers::MPI::Vector &vector)
      {
        Tensor<1, dim> v;
        for (unsigned int d = 0; d < dim; ++d)
          v[d] = vector(node.dofs[d]);
        return v;
      }
    } // namespace

    template <int dim>
    std::vector<ContactPoint<dim>>
    evaluate_contact_points(const std::vector<ContactNode<dim>> &nodes,
                            const TrilinosWrappers::MPI::Vector &displacement,
                            const geometry::Obstacle<dim>       &obstacle,
                            const geometry::ContactDirection     direction)
    {
      std::vector<ContactPoint<dim>> points(nodes.size());
      Tensor<1, dim>                 up;
      up[1] = 1;
      for (unsigned int i = 0; i < nodes.size(); ++i)
        {
          const Tensor<1, dim> u = nodal_vector(nodes[i], displacement);
          points[i].position     = nodes[i].position + u;
          if (direction == geometry::ContactDirection::normal)
            {
              const auto projection =
                obstacle.project(Point<dim>(nodes[i].position + u));
              points[i].gap    = projection.signed_distance;
              points[i].normal = projection.normal;
            }
          else
            {
              points[i].gap =
                obstacle.distance_along(nodes[i].position, up) - u[1];
              points[i].normal = -up;
            }
        }
      return points;
    }

    template <int dim>
    ContactActiveSet<dim>::ContactActiveSet(const unsigned int n_nodes,
                                            const double       c,
                                            const double       mu)
      : state(n_nodes, ContactStatus::inactive)
      , slip_force(n_nodes)
      , confining_force(n_nodes, 0.0)
      , stick_slip(n_nodes, 0.0)
      , constant(c)
      , mu(mu)
    {}

    template <int dim>
    double
    ContactActiveSet<dim>::pressure(
      const ContactNode<dim>              &node,
      const ContactPoint<dim>             &point,
      const TrilinosWrappers::MPI::Vector &residual) const
    {
      return nodal_vector(node, residual) * point.normal / node.area;
    }

    template <int dim>
    unsigned int
    ContactActiveSet<dim>::update(
      const std::vector<ContactNode<dim>>  &nodes,
      const std::vector<ContactPoint<dim>> &points,
      const TrilinosWrappers::MPI::Vector  &residual,
      const std::vector<Tensor<1, dim>>    &slips,
      const bool                            allow_release,
      const bool                            allow_stick,
      const TrilinosWrappers::MPI::Vector  *confining_load)
    {
      unsigned int changes = 0;
      for (unsigned int i = 0; i < nodes.size(); ++i)
        {
          const Tensor<1, dim> &n = points[i].normal;
          const double  lambda    = pressure(nodes[i], points[i], residual);
          const double  bound     = lambda - constant * points[i].gap;
          ContactStatus now       = ContactStatus::inactive;
          slip_force[i]           = Tensor<1, dim>();
          stick_slip[i]           = 0;
          confining_force[i] =
            confining_load ? nodal_vector(nodes[i], *confining_load) * n : 0;
          // The normal stress the friction sees, and its Coulomb bound.
          const double normal = lambda + confining_force[i] / nodes[i].area;
          const double friction_bound =
            bound + confining_force[i] / nodes[i].area;
          // Once releases are barred, an active node stays active (and a
          // slipping node keeps slipping): the set then changes
          // monotonically and the iteration cannot cycle.
          const bool keep =
            !allow_release && state[i] != ContactStatus::inactive;
          if (std::isfinite(points[i].gap) && (bound > 0 || keep))
            {
              now = ContactStatus::slip;
              if (mu > 0)
                {
                  const Tensor<1, dim> r = nodal_vector(nodes[i], residual);
                  const Tensor<1, dim> t = (r - (r * n) * n) / nodes[i].area;
                  const Tensor<1, dim> xi =
                    t - tangential_factor * constant * slips[i];
                  if (xi.norm() <= mu * friction_bound &&
                      (allow_stick || state[i] != ContactStatus::slip))
                    {
                      now           = ContactStatus::stick;
                      stick_slip[i] = slips[i].norm();
                    }
                  else if (normal > 0 && xi.norm() > 0)
                    slip_force[i] =
                      mu * normal * nodes[i].area * xi / xi.norm();
                }
            }
          if (now != state[i] && nodes[i].locally_owned)
            ++changes;
          state[i] = now;
        }
      return changes;
    }

    template <int dim>
    void
    ContactActiveSet<dim>::add_constraints(
      const std::vector<ContactNode<dim>>  &nodes,
      const std::vector<ContactPoint<dim>> &points,
      const std::vector<Tensor<1, dim>>    &slips,
      const AffineConstraints<double>      &supports,
      AffineConstraints<double>            &constraints)
    {
      skipped = 0;
      for (unsigned int i = 0; i < nodes.size(); ++i)
        if (is_active(i))
          {
            const Tensor<1, dim> &n = points[i].normal;
            int                   j = -1;
            for (unsigned int d = 0; d < dim; ++d)
              if (!supports.is_constrained(nodes[i].dofs[d]) &&
                  std::abs(n[d]) >= 0.25 &&
                  (j < 0 || std::abs(n[d]) > std::abs(n[j])))
                j = d;
            if (j < 0)
              {
                ++skipped;
                continue;
              }
            if (state[i] == ContactStatus::stick)
              {
                // du = -gap n - s: the gap closes and the slip of the step
                // returns to zero.
                const Tensor<1, dim> du = -points[i].gap * n - slips[i];
                for (unsigned int d = 0; d < dim; ++d)
                  if (!supports.is_constrained(nodes[i].dofs[d]))
                    {
                      constraints.add_line(nodes[i].dofs[d]);
                      constraints.set_inhomogeneity(nodes[i].dofs[d], du[d]);
                    }
                continue;
              }
            // n . du = -gap, solved for component j.
            const types::global_dof_index row = nodes[i].dofs[j];
            constraints.add_line(row);
            for (unsigned int d = 0; d < dim; ++d)
              if (static_cast<int>(d) != j && n[d] != 0)
                constraints.add_entry(row, nodes[i].dofs[d], -n[d] / n[j]);
            constraints.set_inhomogeneity(row, -points[i].gap / n[j]);
          }
    }

    template <int dim>
    std::vector<std::pair<types::global_dof_index, double>>
    ContactActiveSet<dim>::friction_loads(
      const std::vector<ContactNode<dim>> &nodes) const
    {
      std::vector<std::pair<types::global_dof_index, double>> loads;
      for (unsigned int i = 0; i < nodes.size(); ++i)
        if (state[i] == ContactStatus::slip && nodes[i].locally_owned &&
            slip_force[i].norm() > 0)
          for (unsigned int d = 0; d < dim; ++d)
            loads.emplace_back(nodes[i].dofs[d], slip_force[i][d]);
      return loads;
    }

    template <int dim>
    std::vector<FrictionRow<dim>>
    ContactActiveSet<dim>::friction_rows(
      const std::vector<ContactNode<dim>>  &nodes,
      const std::vector<ContactPoint<dim>> &points) const
    {
      std::vector<FrictionRow<dim>> rows;
      for (unsigned int i = 0; i < nodes.size(); ++i)
        if (state[i] == ContactStatus::slip && slip_force[i].norm() > 0)
          {
            FrictionRow<dim> row;
            for (unsigned int d = 0; d < dim; ++d)
              row.dofs[d] = nodes[i].dofs[d];
            row.normal        = points[i].normal;
            row.direction     = slip_force[i] / slip_force[i].norm();
            row.mu            = mu;
            row.normal_offset = confining_force[i];
            rows.push_back(row);
          }
      return rows;
    }

    template <int dim>
    std::pair<double, double>
    ContactActiveSet<dim>::pressure_range(
      const std::vector<ContactNode<dim>>  &nodes,
      const std::vector<ContactPoint<dim>> &points,
      const TrilinosWrappers::MPI::Vector  &residual) const
    {
      std::pair<double, double> range = {std::numeric_limits<double>::max(),
                                         0.0};
      for (unsigned int i = 0; i < nodes.size(); ++i)
        if (is_active(i))
          {
            const double p = pressure(nodes[i], points[i], residual);
            range.first    = std::min(range.first, p);
            range.second   = std::max(range.second, p);
          }
      return range;
    }

    template <int dim>
    unsigned int
    ContactActiveSet<dim>::n_owned_active(
      const std::vector<ContactNode<dim>> &nodes) const
    {
      unsigned int n = 0;
      for (unsigned int i = 0; i < nodes.size(); ++i)
        if (is_active(i) && nodes[i].locally_owned)
          ++n;
      return n;
    }

    template <int dim>
    double
    ContactActiveSet<dim>::squared_gap_force(
      const std::vector<ContactNode<dim>>  &nodes,
      const std::vector<ContactPoint<dim>> &points) const
    {
      double sum = 0;
      for (unsigned int i = 0; i < nodes.size(); ++i)
        if (is_active(i) && nodes[i].locally_owned)
          sum += std::pow(constant * nodes[i].area * points[i].gap, 2) +
                 std::pow(constant * nodes[i].area * stick_slip[i], 2);
      return sum;
    }

    template <int dim>
    double
    ContactActiveSet<dim>::max_active_gap(
      const std::vector<ContactPoint<dim>> &points) const
    {
      double m = 0;
      for (unsigned int i = 0; i < points.size(); ++i)
        if (is_active(i))
          m = std::max({m, std::abs(points[i].gap), stick_slip[i]});
      return m;
    }

    template <int dim>
    double
    ContactActiveSet<dim>::max_penetration(
      const std::vector<ContactPoint<dim>> &points) const
    {
      double m = 0;
      for (const auto &p : points)
        if (std::isfinite(p.gap))
          m = std::max(m, -p.gap);
      return m;
    }

    template <int dim>
    Tensor<1, dim>
    owned_contact_force(const std::vector<ContactNode<dim>>  &nodes,
                        const std::vector<ContactPoint<dim>> &points,
                        const ContactActiveSet<dim>          &active_set,
                        const TrilinosWrappers::MPI::Vector  &residual)
    {
      Tensor<1, dim> force;
      for (unsigned int i = 0; i < nodes.size(); ++i)
        if (active_set.is_active(i) && nodes[i].locally_owned)
          {
            const Tensor<1, dim> &n = points[i].normal;
            const Tensor<1, dim>  r = nodal_vector(nodes[i], residual);
            force += (r * n) * n;
            if (active_set.status(i) == ContactStatus::stick)
              force += r - (r * n) * n;
            else
              force += active_set.friction_force(i);
          }
      return force;
    }

    template std::vector<ContactPoint<2>>
    evaluate_contact_points<2>(const std::vector<ContactNode<2>> &,
                               const TrilinosWrappers::MPI::Vector &,
                               const geometry::Obstacle<2> &,
                               const geometry::ContactDirection);
    template std::vector<ContactPoint<3>>
    evaluate_contact_points<3>(const std::vector<ContactNode<3>> &,
                               const TrilinosWrappers::MPI::Vector &,
                               const geometry::Obstacle<3> &,
                               const geometry::ContactDirection);
    template class ContactActiveSet<2>;
    template class ContactActiveSet<3>;
    template Tensor<1, 2>
    owned_contact_force<2>(const std::vector<ContactNode<2>> &,
                           const std::vector<ContactPoint<2>> &,
                           const ContactActiveSet<2> &,
                           const TrilinosWrappers::MPI::Vector &);
    template Tensor<1, 3>
    owned_contact_force<3>(const std::vector<ContactNode<3>> &,
                           const std::vector<ContactPoint<3>> &,
                           const ContactActiveSet<3> &,
                           const TrilinosWrappers::MPI::Vector &);
  } // namespace contact
} // namespace rockcut
