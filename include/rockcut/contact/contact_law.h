// Contact kinematics (gap and normal) and the frictionless primal-dual
// active-set law, expressed as constraints on the Newton update.
#ifndef rockcut_contact_contact_law_h
#define rockcut_contact_contact_law_h

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_vector.h>

#include <rockcut/contact/contact_search.h>
#include <rockcut/geometry/obstacle.h>
#include <rockcut/geometry/obstacle_setup.h>

#include <array>
#include <utility>
#include <vector>

namespace rockcut
{
  namespace contact
  {
    using namespace dealii;

    /** Gap and contact direction at one candidate node. */
    template <int dim>
    struct ContactPoint
    {
      /** Gap to the obstacle in m, negative when the node penetrates. */
      double gap = 0;
      /**
       * The unit direction in which the obstacle pushes the node (its
       * outward normal); to first order gap(u + du) = gap(u) + normal . du.
       */
      Tensor<1, dim> normal;
      /** The node's current (deformed) position. */
      Point<dim> position;
    };

    /**
     * Evaluate gap and normal at every candidate node for the displacement
     * @p displacement (ghosted). With ContactDirection::normal the gap is
     * the signed distance of the deformed node; with vertical it is the
     * vertical distance from the reference node to the obstacle minus the
     * vertical displacement (the small-displacement form of step-42).
     */
    template <int dim>
    std::vector<ContactPoint<dim>>
    evaluate_contact_points(const std::vector<ContactNode<dim>> &nodes,
                            const TrilinosWrappers::MPI::Vector &displacement,
                            const geometry::Obstacle<dim>       &obstacle,
                            const geometry::ContactDirection     direction);

    /** The contact state of a candidate node. */
    enum class ContactStatus : char
    {
      inactive,
      slip,
      stick
    };

    /**
     * The equations of a slipping node written with their friction:
     * r - mu (n . r) s = 0 in each component, r the node's residual, n the
     * contact normal and s the unit slip direction.
     */
    template <int dim>
    struct FrictionRow
    {
      /** The node's dofs, one per component. */
      std::array<types::global_dof_index, dim> dofs;
      /** Contact normal n. */
      Tensor<1, dim> normal;
      /** Unit direction s of the friction force on the rock. */
      Tensor<1, dim> direction;
      /** Friction coefficient mu. */
      double mu = 0;
      /**
       * The part of the node's normal force that the residual leaves out
       * (N): the confining pressure's load f_p . n where the friction acts
       * on the total normal stress, else 0. The equations are then
       * r - mu (n . r + normal_offset) s = 0.
       */
      double normal_offset = 0;
    };

    /**
     * The primal-dual active set for Coulomb friction (Hueber, Stadler &
     * Wohlmuth; the frictionless case as in deal.II step-41/42). With the
     * contact pressure lambda = r . n / A and the tangential traction
     * t = (r - (r . n) n)/A read from the residual r = f_int - f_ext at the
     * node (A its lumped area), the penetration -gap and the tangential
     * slip s of the node relative to the obstacle over the load step, a node
     * is
     *  - inactive when lambda + c (-gap) <= 0;
     *  - stuck when |t - c s| <= mu (lambda + c (-gap));
     *  - slipping otherwise.
     * Active nodes get the linearised condition n . du = -gap as an
     * inhomogeneous constraint. Stuck nodes are constrained in every
     * component, so that the slip of the step returns to zero. Slipping
     * nodes carry the friction force mu lambda A (t - c s)/|t - c s| as a
     * nodal load (friction_loads()), with lambda from the last residual:
     * a fixed point inside Newton's iteration. With mu = 0 every active
     * node slips without friction load, the frictionless active set.
     *
     * lambda is the excess of the normal stress over the confining pressure
     * p that the exposed faces carry. Given the confining pressure's nodal
     * load f_p (update()'s @p confining_load), the friction acts on the
     * total normal stress instead: lambda + f_p . n / A replaces lambda in
     * the stick test and in the friction force, which is mu (lambda A +
     * f_p . n) (t - c s)/|t - c s|; f_p . n = p A where the node's faces
     * carry p and 0 where they carry none.
     */
    template <int dim>
    class ContactActiveSet
    {
    public:
      /**
       * Build for @p n_nodes candidates with constant c (Pa/m) and
       * friction coefficient @p mu.
       */
      ContactActiveSet(const unsigned int n_nodes,
                       const double       c,
                       const double       mu = 0);

      /**
       * Recompute the states from the residual (ghosted, without friction
       * loads), the contact points and each node's slip over the step
       * @p slips (one per node, m). With @p allow_release false, active
       * nodes stay active; with @p allow_stick false, slipping nodes keep
       * slipping (safeguards against cycling late in a Newton solve). With
       * @p confining_load (ghosted, N: the confining pressure's nodal load
       * that the residual subtracts) the friction acts on the total normal
       * stress; nullptr: on the contact pressure alone. Returns the number
       * of nodes whose state changed on this rank.
       */
      unsigned int
      update(const std::vector<ContactNode<dim>>  &nodes,
             const std::vector<ContactPoint<dim>> &points,
             const TrilinosWrappers::MPI::Vector  &residual,
             const std::vector<Tensor<1, dim>>    &slips,
             const bool                            allow_release  = true,
             const bool                            allow_stick    = true,
             const TrilinosWrappers::MPI::Vector  *confining_load = nullptr);

      /**
       * Add the constraints of the active nodes to @p constraints (not yet
       * closed). The normal condition is solved for the component with the
       * largest normal part that @p supports leaves free; nodes without such
       * a component are skipped and counted in n_skipped(). Stuck nodes also
       * get du = -gap n - s in their other free components.
       */
      void
      add_constraints(const std::vector<ContactNode<dim>>  &nodes,
                      const std::vector<ContactPoint<dim>> &points,
                      const std::vector<Tensor<1, dim>>    &slips,
                      const AffineConstraints<double>      &supports,
                      AffineConstraints<double>            &constraints);

      /**
       * The friction loads of the slipping nodes this rank owns, as
       * (dof, force in N) pairs, from the last update().
       */
      std::vector<std::pair<types::global_dof_index, double>>
      friction_loads(const std::vector<ContactNode<dim>> &nodes) const;

      /**
       * The friction rows of every slipping node with a compressive
       * pressure held on this rank (owned or ghost), from the last update():
       * the consistent alternative to friction_loads().
       */
      std::vector<FrictionRow<dim>>
      friction_rows(const std::vector<ContactNode<dim>>  &nodes,
                    const std::vector<ContactPoint<dim>> &points) const;

      /** The friction force on the rock at node @p i (0 unless slipping). */
      const Tensor<1, dim> &
      friction_force(const unsigned int i) const
      {
        return slip_force[i];
      }

      /** The state of node @p i. */
      ContactStatus
      status(const unsigned int i) const
      {
        return state[i];
      }

      /** The friction coefficient. */
      double
      friction_coefficient() const
      {
        return mu;
      }

      /** The active-set constant c in Pa/m. */
      double
      active_set_constant() const
      {
        return constant;
      }

      /** Set whether node @p i is active (when candidates are rebuilt). */
      void
      set_active(const unsigned int i, const bool is_active)
      {
        state[i] = is_active ? ContactStatus::slip : ContactStatus::inactive;
      }

      /** Whether node @p i is active. */
      bool
      is_active(const unsigned int i) const
      {
        return state[i] != ContactStatus::inactive;
      }

      /** Contact pressure of node @p i from @p residual, in Pa. */
      double
      pressure(const ContactNode<dim>              &node,
               const ContactPoint<dim>             &point,
               const TrilinosWrappers::MPI::Vector &residual) const;



      /**
       * Smallest and largest contact pressure (Pa) over the active nodes
       * held on this rank, from @p residual; {max double, 0} if none.
       */
      std::pair<double, double>
      pressure_range(const std::vector<ContactNode<dim>>  &nodes,
                     const std::vector<ContactPoint<dim>> &points,
                     const TrilinosWrappers::MPI::Vector  &residual) const;

      /** Number of active nodes this rank owns. */
      unsigned int
      n_owned_active(const std::vector<ContactNode<dim>> &nodes) const;

      /** Active nodes that could not be constrained, on this rank. */
      unsigned int
      n_skipped() const
      {
        return skipped;
      }

      /**
       * Sum over the active nodes this rank owns of (c A gap)^2 (plus
       * (c A slip)^2 at stuck nodes): the squared
       * force a penalty spring of stiffness c A would need to close the
       * gaps. It makes the gaps visible to the line search.
       */
      double
      squared_gap_force(const std::vector<ContactNode<dim>>  &nodes,
                        const std::vector<ContactPoint<dim>> &points) const;

      /** Largest |gap| (and |slip| at stuck nodes) over the active nodes. */
      double
      max_active_gap(const std::vector<ContactPoint<dim>> &points) const;

      /** Largest penetration (-gap) over all nodes (this rank), >= 0. */
      double
      max_penetration(const std::vector<ContactPoint<dim>> &points) const;

    private:
      std::vector<ContactStatus>  state;
      std::vector<Tensor<1, dim>> slip_force;
      /** f_p . n of each node at the last update (0 without). */
      std::vector<double> confining_force;
      /** |slip| of stuck nodes at the last update (a constraint error). */
      std::vector<double> stick_slip;
      double              constant;
      double              mu;
      unsigned int        skipped = 0;
      /**
       * c_T/c of the slip test: a smaller tangential constant weighs the
       * last traction more than the new slip, which keeps the fixed point
       * on the friction force from oscillating where the slip is small.
       */
      static constexpr double tangential_factor = 1e-2;
    };

    /**
     * The resultant force the obstacle exerts on the rock: the sum over the
     * active nodes this rank owns of the normal part (r . n) n of their
     * residual plus the friction: the tangential part of r at stuck nodes,
     * the friction load at slipping nodes. (Taking only the normal part of
     * r keeps support reactions at nodes that also lie on a support out;
     * sum over ranks with Utilities::MPI::sum.)
     */
    template <int dim>
    Tensor<1, dim>
    owned_contact_force(const std::vector<ContactNode<dim>>  &nodes,
                        const std::vector<ContactPoint<dim>> &points,
                        const ContactActiveSet<dim>          &active_set,
                        const TrilinosWrappers::MPI::Vector  &residual);
  } // namespace contact
} // namespace rockcut

#endif
