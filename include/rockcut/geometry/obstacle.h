// Rigid obstacles (the PDC cutter, a sphere, a flat punch) described by an
// exact signed distance.
#ifndef rockcut_geometry_obstacle_h
#define rockcut_geometry_obstacle_h

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <string>
#include <vector>

namespace rockcut
{
  namespace geometry
  {
    using namespace dealii;

    /**
     * The result of projecting a point onto an obstacle's surface.
     */
    template <int dim>
    struct SurfaceProjection
    {
      /** Distance to the surface, positive outside the obstacle. */
      double signed_distance = 0;
      /** The closest point on the surface. */
      Point<dim> closest_point;
      /** The outward unit normal of the obstacle at the closest point. */
      Tensor<1, dim> normal;
    };

    /**
     * A rigid body that moves by translation. Derived classes describe the
     * shape in a reference placement in which the body's lowest point is at
     * the origin; the current placement adds a translation.
     */
    template <int dim>
    class Obstacle
    {
    public:
      virtual ~Obstacle() = default;

      /** Project @p x (reference placement) onto the surface. */
      virtual SurfaceProjection<dim>
      project_reference(const Point<dim> &x) const = 0;

      /** An axis-aligned box containing the body in reference placement. */
      virtual BoundingBox<dim>
      reference_bounding_box() const = 0;

      /** A short name for output. */
      virtual std::string
      name() const = 0;

      /**
       * Points on the body's convex corners, reference placement: where a
       * corner can pierce a rock face between two nodes, which
       * node-to-surface contact does not see. Empty (the default) for
       * bodies without corners, or whose corners are not sampled.
       */
      virtual std::vector<Point<dim>>
      reference_corners() const
      {
        return {};
      }

      /** Set the current translation of the body. */
      void
      set_translation(const Tensor<1, dim> &translation);

      /** The current translation (= the position of the lowest point). */
      const Tensor<1, dim> &
      translation() const
      {
        return current_translation_;
      }

      /** Project @p x (current placement) onto the surface. */
      SurfaceProjection<dim>
      project(const Point<dim> &x) const;

      /** Signed distance of @p x (current placement). */
      double
      signed_distance(const Point<dim> &x) const
      {
        return project(x).signed_distance;
      }

      /**
       * Distance from @p x to the surface along the unit vector
       * @p direction: positive if the ray from x along direction hits the
       * body, negative if x is inside (then the distance back along
       * -direction to the surface). Returns +infinity if the ray misses.
       * Found by sphere tracing on the signed distance, which is exact for a
       * true distance function.
       */
      virtual double
      distance_along(const Point<dim>     &x,
                     const Tensor<1, dim> &direction) const;

      /** The bounding box in the current placement. */
      BoundingBox<dim>
      bounding_box() const;

    private:
      Tensor<1, dim> current_translation_;
    };

    /** A sphere (a circle in 2D, i.e. a cylinder in plane strain). */
    template <int dim>
    class SphereObstacle : public Obstacle<dim>
    {
    public:
      /** A sphere of the given radius, lowest point at the origin. */
      explicit SphereObstacle(const double radius);

      SurfaceProjection<dim>
      project_reference(const Point<dim> &x) const override;
      BoundingBox<dim>
      reference_bounding_box() const override;
      std::string
      name() const override
      {
        return "sphere";
      }
      /** Exact ray-sphere intersection. */
      double
      distance_along(const Point<dim>     &x,
                     const Tensor<1, dim> &direction) const override;

    private:
      double     radius;
      Point<dim> center;
    };

    /**
     * A box-shaped flat punch: half-width in x, half-length in z (3D) and a
     * height; its flat bottom face is centred at the origin.
     */
    template <int dim>
    class FlatPunchObstacle : public Obstacle<dim>
    {
    public:
      /** Build the punch; half_length is ignored in 2D. */
      FlatPunchObstacle(const double half_width,
                        const double half_length,
                        const double height);

      SurfaceProjection<dim>
      project_reference(const Point<dim> &x) const override;
      BoundingBox<dim>
      reference_bounding_box() const override;
      std::string
      name() const override
      {
        return "flat punch";
      }
      /** Exact ray-box intersection (slab method). */
      double
      distance_along(const Point<dim>     &x,
                     const Tensor<1, dim> &direction) const override;

    private:
      Point<dim> center;
      Point<dim> half_size;
    };
  } // namespace geometry
} // namespace rockcut

#endif
