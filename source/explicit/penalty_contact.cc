#include <rockcut/explicit/penalty_contact.h>

#include <algorithm>
#include <map>

namespace rockcut
{
  namespace explicit_dynamics
  {
    template <int dim>
    PenaltyContact<dim>::PenaltyContact(
      const solver::FEModel<dim>         &model,
      const DofLayout<dim>               &layout,
      const std::set<types::boundary_id> &boundaries,
      const BoundingBox<dim>             &search_box,
      const double                        kappa,
      const double                        mu)
      : model(model)
      , layout(layout)
      , surface(boundaries)
      , search_box(search_box)
      , kappa(kappa)
      , mu(mu)
    {
      surface.set_eroded_flags(&model.eroded);
      rebuild();
    }

    template <int dim>
    void
    PenaltyContact<dim>::rebuild()
    {
      std::map<types::global_dof_index, Tensor<1, dim>> previous;
      for (const Node &n : nodes)
        previous[n.node.dofs[0]] = n.tangential_force;
      const auto area       = contact::lumped_boundary_area(model.dof_handler,
                                                      model.mapping,
                                                      surface,
                                                      model.owned,
                                                      model.relevant,
                                                      model.comm);
      const auto candidates = contact::find_contact_nodes(model.dof_handler,
                                                          model.mapping,
                                                          surface,
                                                          search_box,
                                                          model.hanging_nodes,
                                                          area,
                                                          model.owned);
      nodes.clear();
      for (const auto &candidate : candidates)
        if (candidate.locally_owned)
          {
            Node n;
            n.node = candidate;
            for (unsigned int d = 0; d < dim; ++d)
              n.local_dofs[d] = layout.local_index(candidate.dofs[d]);
            const auto old = previous.find(candidate.dofs[0]);
            if (old != previous.end())
              n.tangential_force = old->second;
            n.point.position = candidate.position;
            n.point.gap      = std::numeric_limits<double>::max();
            nodes.push_back(n);
          }
    }

    template <int dim>
    double
    PenaltyContact<dim>::friction(Node                 &n,
                                  const Tensor<1, dim> &slip,
                                  const double          normal_force) const
    {
      const Tensor<1, dim> &normal = n.point.normal;
      // The last tangential force, turned into the current tangent plane
      // with its magnitude kept, plus the stick spring on the new slip.
      Tensor<1, dim> previous = n.tangential_force;
      const double   size     = previous.norm();
      previous -= (previous * normal) * normal;
      if (previous.norm() > 0)
        previous *= size / previous.norm();
      const Tensor<1, dim> tangential_slip = slip - (slip * normal) * normal;
      const Tensor<1, dim> trial = previous - n.stiffness * tangential_slip;
      const double         limit = mu * normal_force;
      const double         trial_size = trial.norm();
      n.stick                         = trial_size <= limit;
      if (n.stick)
        {
          n.tangential_force = trial;
          return 0;
        }
      n.tangential_force = trial * (limit / trial_size);
      return limit * (trial_size - limit) / n.stiffness;
    }

    template <int dim>
    ContactTotals<dim>
    PenaltyContact<dim>::apply(const VectorType              &u,
                               const VectorType              &du,
                               const geometry::Obstacle<dim> &obstacle,
                               const Tensor<1, dim>          &obstacle_motion,
                               const VectorType              &mass,
                               const double                   dt,
                               VectorType                    &force,
                               const VectorType              *pressure_force)
    {
      ContactTotals<dim>     totals;
      const BoundingBox<dim> box = obstacle.bounding_box();
      for (Node &n : nodes)
        {
          Point<dim>     x = n.node.position;
          Tensor<1, dim> slip;
          for (unsigned int d = 0; d < dim; ++d)
            {
              x[d] += u.local_element(n.local_dofs[d]);
              slip[d] = du.local_element(n.local_dofs[d]) - obstacle_motion[d];
            }
          n.point.position = x;
          n.force          = Tensor<1, dim>();
          const bool near  = box.point_inside(x, 1e-12);
          const auto projection =
            near ? obstacle.project(x) : geometry::SurfaceProjection<dim>();
          const double m = mass.local_element(n.local_dofs[0]);
          if (!near || projection.signed_distance >= 0 || !(m > 0))
            {
              // Opening releases the stick spring: its energy is lost.
              if (n.in_contact && n.stiffness > 0)
                totals.friction_work +=
                  n.tangential_force.norm_square() / (2 * n.stiffness);
              n.in_contact       = false;
              n.tangential_force = Tensor<1, dim>();
              n.point.gap        = near ? projection.signed_distance :
                                          std::numeric_limits<double>::max();
              continue;
            }
          n.point.gap               = projection.signed_distance;
          n.point.normal            = projection.normal;
          n.stiffness               = kappa * m / (dt * dt);
          n.in_contact              = true;
          const double normal_force = -n.stiffness * n.point.gap;
          double       pressed      = normal_force;
          if (pressure_force != nullptr)
            {
              double share = 0;
              for (unsigned int d = 0; d < dim; ++d)
                share += pressure_force->local_element(n.local_dofs[d]) *
                         n.point.normal[d];
              pressed += std::max(share, 0.0);
            }
          totals.friction_work += friction(n, slip, pressed);
          n.force = normal_force * n.point.normal + n.tangential_force;
          for (unsigned int d = 0; d < dim; ++d)
            force.local_element(n.local_dofs[d]) += n.force[d];
          totals.force += n.force;
          if (part_sorter != nullptr)
            totals.parts.add(part_sorter->part(n.point.normal), n.force);
          ++totals.n_contact;
          totals.n_stick += n.stick;
          totals.max_penetration =
            std::max(totals.max_penetration, -n.point.gap);
        }
      return totals;
    }

    template <int dim>
    double
    PenaltyContact<dim>::spring_energy() const
    {
      double energy = 0;
      for (const Node &n : nodes)
        if (n.in_contact)
          energy += 0.5 * n.stiffness * n.point.gap * n.point.gap +
                    n.tangential_force.norm_square() / (2 * n.stiffness);
      return energy;
    }

    template <int dim>
    void
    PenaltyContact<dim>::fill_state(
      solver::ContactState<dim>     &state,
      TrilinosWrappers::MPI::Vector &contact_force) const
    {
      state.nodes.clear();
      state.points.clear();
      TrilinosWrappers::MPI::Vector owned(model.owned, model.comm);
      for (const Node &n : nodes)
        {
          state.nodes.push_back(n.node);
          state.points.push_back(n.point);
          for (unsigned int d = 0; d < dim; ++d)
            owned[n.node.dofs[d]] = n.force[d];
        }
      owned.compress(VectorOperation::insert);
      contact_force.reinit(model.owned, model.relevant, model.comm);
      contact_force = owned;
      state.active_set =
        contact::ContactActiveSet<dim>(nodes.size(), kappa, mu);
      for (unsigned int i = 0; i < nodes.size(); ++i)
        state.active_set.set_active(i, nodes[i].in_contact);
    }

    template class PenaltyContact<2>;
    template class PenaltyContact<3>;
  } // namespace explicit_dynamics
} // namespace rockcut
