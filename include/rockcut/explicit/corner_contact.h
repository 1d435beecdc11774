// Penalty contact of the rigid obstacle's corners against the rock's
// exposed faces: the second pass of a two-pass contact, for the corners
// that node-to-surface contact lets through the faces between nodes.
#ifndef rockcut_explicit_corner_contact_h
#define rockcut_explicit_corner_contact_h

#include <deal.II/base/bounding_box.h>

#include <rockcut/explicit/dof_layout.h>
#include <rockcut/geometry/exposed_surface.h>
#include <rockcut/solver/fe_model.h>

#include <array>
#include <set>
#include <vector>

namespace rockcut
{
  namespace explicit_dynamics
  {
    /** What the corner contact did in one force evaluation on this rank. */
    template <int dim>
    struct CornerTotals
    {
      /** The force the corners exert on the rock (N/m in 2D). */
      Tensor<1, dim> force;
      /** Corners pressing on the rock's surface from an owned cell. */
      unsigned int n_active = 0;
      /**
       * Corners inside an owned cell farther than the cell's size from
       * every exposed face: they went through the surface unseen (should
       * stay 0 with the contact on); they get no force.
       */
      unsigned int n_buried = 0;
      /** The deepest corner below the rock's surface, m. */
      double max_depth = 0;
      /** The energy of the corner springs, J (J/m in 2D). */
      double spring_energy = 0;
      /**
       * The spring energy released this evaluation because a spring's
       * stiffness fell (J, J/m in 2D): lost from the springs, not put into
       * the rock.
       */
      double released = 0;
    };

    /**
     * Corner-to-surface penalty contact in 2D with Q1 cells. The rigid
     * obstacle's corners (geometry::Obstacle::reference_corners(), the apexes
     * of the cutter's rounded edges) are slave points, the rock's exposed faces
     * master segments. A corner at P inside a surviving owned cell (the
     * quadrilateral of its current vertices) is inside the rock, at the
     * distance d from the nearest exposed face of the local (owned and ghost)
     * cells: with q = a + s (b - a) the point of that face nearest to P
     * (s in [0, 1]), the spring energy k e^2/2 of the stretch e = d - d0
     * pushes the face's nodes by (1 - s) k e n and s k e n (n = (P - q)/d),
     * and the obstacle by the reaction. d is continuous as P moves across
     * cells and faces and these forces are the exact gradient, so the
     * spring is conservative while k and d0 stay.
     *
     * Each corner's contact has a state (k, d0, e), the same on every rank:
     * - a corner that comes in from outside starts with d0 = 0 (it is as
     *   deep as one step took it, as a node's spring); one that meets a
     *   face while already inside the rock (buried, or on faces a removal
     *   has just exposed) starts with d0 = d, no force, instead of an energy
     *   nothing put in; d0 only falls (d0 = min(d0, d)), which takes no
     *   energy;
     * - k = (kappa/2) m/dt^2 from the face's smaller positive nodal mass
     *   (assembled, mass-scaled; a hanging node has none of its own) and
     *   the step dt given (no shorter than the step taken), and it only
     *   falls within a contact, so that the
     *   pair's omega^2 grows by at most kappa/(2 dt^2), half of what a node's
     *   spring adds (ExplicitDynamics::step_factor() allows for both); the
     *   energy a falling k releases is reported as released;
     * - after a removal changes the faces the stretch e is kept (d0 = d -
     *   e, or 0 if that is negative), so a new nearest face neither loads
     *   nor unloads the spring;
     * - it ends when the corner is in no surviving cell of any rank.
     *
     * It is frictionless. Without this pass a corner enters a cell between
     * two nodes, crushes it from inside, and its back nodes end up inside
     * the obstacle; when erosion then exposes them, the node springs throw
     * them out with an energy nothing put in.
     */
    template <int dim>
    class CornerContact
    {
    public:
      /**
       * Corners @p reference_corners (reference placement of the obstacle)
       * against the faces of @p model's surface @p boundaries and the faces
       * erosion exposes, for cells near @p search_box; @p kappa is the
       * node contact's stiffness factor. Requires dim = 2 and Q1.
       */
      CornerContact(const solver::FEModel<dim>         &model,
                    const DofLayout<dim>               &layout,
                    const std::vector<Point<dim>>      &reference_corners,
                    const std::set<types::boundary_id> &boundaries,
                    const BoundingBox<dim>             &search_box,
                    const double                        kappa);

      /**
       * Collect the surviving owned cells and the exposed faces of the
       * surviving local cells near the search box (after erosion); the
       * next apply() keeps each contact's stretch on the new faces.
       */
      void
      rebuild();

      /**
       * The corner forces at the displacement @p u (owned and ghost
       * entries read) with the obstacle translated by @p translation,
       * nodal masses @p mass (owned and ghost entries) and the step @p dt,
       * added to the local entries of @p force (before its compress), and
       * the contacts' state updated on all ranks (collective). With
       * @p measure_only the depth is measured and nothing is applied or
       * updated.
       */
      CornerTotals<dim>
      apply(const VectorType     &u,
            const Tensor<1, dim> &translation,
            const VectorType     &mass,
            const double          dt,
            const bool            measure_only,
            VectorType           &force);

    private:
      /** A surviving owned cell near the search box. */
      struct Cell
      {
        /** Local indices of its vertices' dofs, [vertex][component]. */
        std::array<std::array<unsigned int, dim>, 4> dofs;
        /** Reference vertex positions. */
        std::array<Point<dim>, 4> vertices;
        /** The cell's diameter in the reference mesh, m. */
        double diameter = 0;
      };

      /** An exposed face of a surviving local cell. */
      struct Face
      {
        /** Local indices of its two vertices' dofs, [vertex][component]. */
        std::array<std::array<unsigned int, dim>, 2> dofs;
        /** Reference positions of the two vertices. */
        std::array<Point<dim>, 2> vertices;
      };

      /** The state of one corner's contact (0 while out of contact). */
      struct State
      {
        /** Values of 'active' (doubles for the reduction over the ranks). */
        static constexpr double outside = 0, in_contact = 1, buried = 2;
        /**
         * in_contact, buried (inside the rock too far from its faces) or
         * outside.
         */
        double active = outside;
        /** The spring's stiffness k, N/m (N/m^2 in 2D). */
        double stiffness = 0;
        /** The depth d0 at which the spring is unstretched, m. */
        double offset = 0;
        /** The stretch e = d - d0, m. */
        double stretch = 0;
      };

      /** Where a corner meets the surface. */
      struct SurfacePoint
      {
        /** The face (index into faces), or -1. */
        int face = -1;
        /** Distance from the corner, m. */
        double distance = 0;
        /** Position s in [0, 1] along the face. */
        double position = 0;
        /** The nearest point q. */
        Point<dim> point;
      };

      /** The exposed face nearest to @p p. */
      SurfacePoint
      nearest_face(const Point<dim> &p, const VectorType &u) const;

      /**
       * The state @p next of a contact in state @p previous (possibly
       * out of contact) whose corner is at @p hit, with the face's
       * stiffness @p k_face; a fall of k goes into @p totals.
       */
      State
      next_state(const State        &previous,
                 const SurfacePoint &hit,
                 const double        k_face,
                 CornerTotals<dim>  &totals) const;

      /** The stiffness of a spring on @p face at step @p dt (0: none). */
      double
      face_stiffness(const Face       &face,
                     const VectorType &mass,
                     const double      dt) const;

      /**
       * The spring of state @p s of corner @p p on @p hit: its nodal
       * forces into @p force, its force and energy into @p totals.
       */
      void
      push_face(const Point<dim>   &p,
                const SurfacePoint &hit,
                const State        &s,
                CornerTotals<dim>  &totals,
                VectorType         &force) const;

      const solver::FEModel<dim>   &model;
      const DofLayout<dim>         &layout;
      std::vector<Point<dim>>       reference;
      geometry::ExposedSurface<dim> surface;
      BoundingBox<dim>              search_box;
      double                        kappa;
      std::vector<Cell>             cells;
      std::vector<Face>             faces;
      /** Each corner's contact state, the same on every rank. */
      std::vector<State> state;
      /** Whether the faces changed since the last apply(). */
      bool faces_changed = false;
    };
  } // namespace explicit_dynamics
} // namespace rockcut

#endif
