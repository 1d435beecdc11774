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
    };

    /**
     * Corner-to-surface penalty contact in 2D with Q1 cells. The rigid
     * obstacle's corners (geometry::Obstacle::reference_corners(), the apexes
     * of the cutter's rounded edges) are slave points, the rock's exposed faces
     * master segments. A corner at P inside a surviving owned cell (the
     * quadrilateral of its current vertices) is inside the rock; it
     * presses on the nearest exposed face of the local (owned and ghost)
     * cells: with q = a + s (b - a) the point of that face nearest to P
     * (s in [0, 1]), the spring energy k |P - q|^2/2 pushes the face's
     * nodes by (1 - s) k (P - q) and s k (P - q), and the obstacle by the
     * reaction. The distance to the surface is continuous as P moves
     * across cells and faces, and these forces are its exact gradient, so
     * the spring is conservative while k stays: k = (kappa/2) min(m_a,
     * m_b)/dt^2 from the face's two nodal masses (assembled, mass-scaled),
     * the same at every s, which adds at most kappa/(2 dt^2) to omega^2 of
     * the pair, half of what a node's contact spring adds; the time step
     * allows for both (ExplicitDynamics::step_factor()). It is
     * frictionless. Without this pass a corner enters a cell between two
     * nodes, crushes it from inside, and its back nodes end up inside the
     * obstacle; when erosion then exposes them, the node springs throw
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
       * surviving local cells near the search box (after erosion).
       */
      void
      rebuild();

      /**
       * The corner forces at the displacement @p u (owned and ghost
       * entries read) with the obstacle translated by @p translation,
       * nodal masses @p mass (owned and ghost entries) and the step @p dt,
       * added to the local entries of @p force (before its compress). With
       * @p measure_only the depth is measured and nothing is applied.
       */
      CornerTotals<dim>
      apply(const VectorType     &u,
            const Tensor<1, dim> &translation,
            const VectorType     &mass,
            const double          dt,
            const bool            measure_only,
            VectorType           &force) const;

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

      /** The vertex dofs of a local cell, [vertex][component]. */
      std::array<std::array<unsigned int, dim>, 4>
      vertex_dofs(
        const typename DoFHandler<dim>::active_cell_iterator &cell) const;

      /** The current position of a point with reference @p x and dofs. */
      Point<dim>
      current(const Point<dim>                    &x,
              const std::array<unsigned int, dim> &dofs,
              const VectorType                    &u) const;

      /** The exposed face nearest to @p p. */
      SurfacePoint
      nearest_face(const Point<dim> &p, const VectorType &u) const;

      /**
       * The corner spring of corner @p p on @p hit at step @p dt: its
       * nodal forces into @p force, its force and energy into @p totals.
       */
      void
      push_face(const Point<dim>   &p,
                const SurfacePoint &hit,
                const VectorType   &mass,
                const double        dt,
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
    };
  } // namespace explicit_dynamics
} // namespace rockcut

#endif
