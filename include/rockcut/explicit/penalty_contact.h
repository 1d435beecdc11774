// Penalty contact of the rock's exposed surface nodes against the rigid
// obstacle's signed distance, with Coulomb friction by a tangential
// return map.
#ifndef rockcut_explicit_penalty_contact_h
#define rockcut_explicit_penalty_contact_h

#include <deal.II/base/bounding_box.h>

#include <rockcut/contact/contact_search.h>
#include <rockcut/explicit/cutter_parts.h>
#include <rockcut/explicit/dof_layout.h>
#include <rockcut/geometry/obstacle.h>
#include <rockcut/solver/newton_solver.h>

#include <set>
#include <vector>

namespace rockcut
{
  namespace explicit_dynamics
  {
    /** What the contact did in one step on this rank. */
    template <int dim>
    struct ContactTotals
    {
      /**
       * The force the obstacle exerts on the rock, summed over the owned
       * nodes (N/m in 2D, N in 3D).
       */
      Tensor<1, dim> force;
      /** Energy dissipated by friction in the step, J (J/m in 2D). */
      double friction_work = 0;
      /** Owned nodes in contact. */
      unsigned int n_contact = 0;
      /** Owned nodes in contact whose friction is inside the cone. */
      unsigned int n_stick = 0;
      /** Largest penetration of an owned node, m. */
      double max_penetration = 0;
      /** The force split by cutter part (with a part sorter). */
      CutterPartForces<dim> parts;
    };

    /**
     * Node-to-surface penalty contact. The candidates are the nodes of the
     * exposed surface (contact::find_contact_nodes on the contact
     * boundaries and the faces erosion exposed, inside the obstacle's
     * swept box); this rank treats the ones it owns. A node at x = X + u
     * with signed distance g < 0 to the obstacle gets the normal force
     * k (-g) n, n the obstacle's outward normal at the closest point, with
     * the penalty stiffness k = kappa m / dt^2 from the node's lumped
     * (mass-scaled) mass m and the time step: the stiffness that a mass m
     * can carry at that step (doc/explicit.md gives the stability bound).
     * The tangential force is a stick spring of the same stiffness on the
     * slip relative to the obstacle, returned to the Coulomb cone
     * |f_T| <= mu |f_N| (a return map), which dissipates
     * |f_T| (|f_T,trial| - |f_T|)/k.
     */
    template <int dim>
    class PenaltyContact
    {
    public:
      /**
       * Contact of @p model's surface @p boundaries (and exposed faces)
       * inside @p search_box, penalty factor @p kappa, friction
       * coefficient @p mu.
       */
      PenaltyContact(const solver::FEModel<dim>         &model,
                     const DofLayout<dim>               &layout,
                     const std::set<types::boundary_id> &boundaries,
                     const BoundingBox<dim>             &search_box,
                     const double                        kappa,
                     const double                        mu);

      /**
       * Collect the candidates on the current exposed surface (all ranks);
       * nodes that stay candidates keep their tangential force.
       */
      void
      rebuild();

      /**
       * The contact forces at the displacement @p u (owned entries read)
       * against @p obstacle in its current placement, the slip over the
       * step being the increment @p du minus the obstacle's motion
       * @p obstacle_motion; the forces are added to the owned entries of
       * @p force. @p mass holds the owned nodal masses, @p dt the step.
       * With @p pressure_force (the confining pressure's nodal forces,
       * owned entries) the friction acts on the total normal force: the
       * penalty force plus the pressure's share along the contact normal,
       * the friction of a contact the mud does not enter.
       */
      ContactTotals<dim>
      apply(const VectorType              &u,
            const VectorType              &du,
            const geometry::Obstacle<dim> &obstacle,
            const Tensor<1, dim>          &obstacle_motion,
            const VectorType              &mass,
            const double                   dt,
            VectorType                    &force,
            const VectorType              *pressure_force = nullptr);

      /**
       * The energy stored in the penalty springs (normal and tangential)
       * of the owned nodes, J (J/m in 2D).
       */
      double
      spring_energy() const;

      /**
       * The candidates, their gaps and normals and which are in contact,
       * in the form the visualization reads, with @p contact_force the
       * contact force of each node at its dofs (a ghosted vector of the
       * model's layout).
       */
      void
      fill_state(solver::ContactState<dim>     &state,
                 TrilinosWrappers::MPI::Vector &contact_force) const;

      /** The number of candidates this rank owns. */
      unsigned int
      n_candidates() const
      {
        return nodes.size();
      }

      /**
       * Split the force by cutter part with @p sorter (kept by the caller;
       * null: no split).
       */
      void
      set_part_sorter(const CutterPartSorter<dim> *sorter)
      {
        part_sorter = sorter;
      }

    private:
      /** A candidate node and its contact state. */
      struct Node
      {
        contact::ContactNode<dim>     node;
        std::array<unsigned int, dim> local_dofs;
        Tensor<1, dim>                tangential_force;
        Tensor<1, dim>                force;
        contact::ContactPoint<dim>    point;
        double                        stiffness  = 0;
        bool                          in_contact = false;
        /** Whether the last friction update stayed inside the cone. */
        bool stick = false;
      };

      /**
       * Update the tangential force of @p n by its stick spring on @p slip
       * and bring it back to the Coulomb cone of the normal force
       * @p normal_force; returns the work the slip dissipated.
       */
      double
      friction(Node                 &n,
               const Tensor<1, dim> &slip,
               const double          normal_force) const;

      const solver::FEModel<dim>   &model;
      const DofLayout<dim>         &layout;
      geometry::ExposedSurface<dim> surface;
      BoundingBox<dim>              search_box;
      double                        kappa;
      double                        mu;
      const CutterPartSorter<dim>  *part_sorter = nullptr;
      std::vector<Node>             nodes;
    };
  } // namespace explicit_dynamics
} // namespace rockcut

#endif
