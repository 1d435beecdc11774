// The rigid PDC cutter: a cylinder with a chamfer ring, tilted by the
// back-rake angle (3D), or its cross-section in the cutting plane (2D).
#ifndef rockcut_geometry_pdc_cutter_h
#define rockcut_geometry_pdc_cutter_h

#include <deal.II/base/parameter_handler.h>

#include <rockcut/geometry/obstacle.h>

#include <array>
#include <memory>
#include <vector>

namespace rockcut
{
  namespace geometry
  {
    using namespace dealii;

    /**
     * Parameters of subsection "Cutter". Lengths in m, angles in rad.
     */
    struct CutterParameters
    {
      /** Cutter diameter (phi_c in the paper). */
      double diameter = 16e-3;
      /** Thickness d of the full-section portion (length along the axis). */
      double thickness = 3e-3;
      /** Chamfer size: the chamfer's leg along the cutter axis; 0 = sharp. */
      double chamfer_size = 0.016 * 0.0254;
      /** Chamfer angle, measured from the cutter face. */
      double chamfer_angle = M_PI / 4;
      /** Back-rake angle: between the vertical and the cutter face. */
      double back_rake_angle = 20 * M_PI / 180;
      /** Depth of cut below the original surface, from the lowest edge. */
      double depth_of_cut = 0.05 * 0.0254;
      /** Azimuth of the cut direction in the horizontal x-z plane. */
      double cut_direction = 0;
      /** Length of the cut (horizontal travel after indentation). */
      double cut_length = 2e-3;
      /** x coordinate of the cutter's lowest point at the start. */
      double initial_position = 3e-3;
      /**
       * Whether the cut starts at the end of a groove the cutter has already
       * cut from the sample's face x = 0 to the initial position.
       */
      bool pre_cut_groove = false;
      /** z coordinate of the cutter's axis plane (3D only). */
      double lateral_position = 0;
      /** Radius to which the cutter's edges are rounded (edge hone). */
      double edge_radius = 0.02e-3;
      /**
       * Thickness t of crushed rock built up on the face (2D): a wedge
       * that moves with the cutter, on the face from the lowest point (thin)
       * to the face point at the original surface (t thick along the face
       * normal); 0: none.
       */
      double build_up_thickness = 0;

      /** Declare the entries of subsection "Cutter". */
      static void
      declare(ParameterHandler &prm);
      /**
       * Read the entries of subsection "Cutter" and check the geometry
       * (chamfer smaller than the thickness and the radius).
       */
      void
      parse(ParameterHandler &prm);
    };

    /**
     * A convex polygon with its corners rounded to a radius r, with an exact
     * signed distance: the rounded polygon is the polygon inset by r,
     * dilated by a disc of radius r, so its distance is the inset polygon's
     * minus r, and its normal is continuous everywhere outside the inset
     * polygon.
     */
    class ConvexPolygon
    {
    public:
      /**
       * Vertices in counter-clockwise order (repeated vertices are dropped)
       * and the corner radius (0: sharp corners).
       */
      ConvexPolygon(const std::vector<Point<2>> &vertices,
                    const double                 corner_radius = 0);

      /** Project @p x onto the boundary (outward normal, signed distance). */
      SurfaceProjection<2>
      project(const Point<2> &x) const;

      /** The vertices of the inset polygon (the centres of the corner arcs). */
      const std::vector<Point<2>> &
      vertices() const
      {
        return corners;
      }

      /**
       * The outermost point of each rounded corner: the inset vertex moved
       * by the radius along the bisector of its two edges' outward normals
       * (the vertex itself for sharp corners).
       */
      std::vector<Point<2>>
      corner_apexes() const;

      /** The corner radius. */
      double
      corner_radius() const
      {
        return radius;
      }

    private:
      std::vector<Point<2>> corners;
      double                radius;
    };

    /**
     * The rigid PDC cutter. Its profile in the meridional (a, s) plane, with
     * a the distance from the face along the axis into the body and s the
     * coordinate along the face, is the rectangle [0, d] x [-R, R] with the
     * two chamfer corners cut off. In 2D the cutter is that cross-section
     * (plane strain); in 3D it is the solid of revolution of the profile
     * about the axis, so its signed distance is the profile's distance at
     * (a, r) with r the distance from the axis. The axis points from the
     * face backwards and upwards, tilted by the back-rake from the cut
     * direction; the face looks forward and down.
     *
     * In 2D the cutter may carry a build-up: crushed rock compacted on the
     * face ahead of the cutting edge, as the DEM shows and element erosion
     * removes (see doc/discrepancy.md). It is a rigid wedge moving with the
     * cutter (the triangle of the lowest point, the face point at the
     * original surface and the point t in front of it along the face
     * normal), and the obstacle is
     * the union of the cutter and the wedge: the signed distance is the
     * smaller of the two, so the rock meets whichever is nearer.
     */
    template <int dim>
    class PDCCutter : public Obstacle<dim>
    {
    public:
      /** Build from the parameters. */
      explicit PDCCutter(const CutterParameters &parameters);

      SurfaceProjection<dim>
      project_reference(const Point<dim> &x) const override;
      BoundingBox<dim>
      reference_bounding_box() const override;
      std::string
      name() const override
      {
        return "PDC cutter";
      }

      /**
       * In 2D the apexes of the profile's rounded corners (and of the
       * build-up wedge's, where they lie on the union's surface). In 3D
       * the edges are circles and none are returned.
       */
      std::vector<Point<dim>>
      reference_corners() const override;

      /** Unit vector of the cut direction (horizontal). */
      const Tensor<1, dim> &
      cut_direction() const
      {
        return e_cut;
      }

      /** Unit axis vector from the face into the body. */
      const Tensor<1, dim> &
      axis() const
      {
        return e_axis;
      }

      /** Unit vector in the face, in the cutting plane, pointing up. */
      const Tensor<1, dim> &
      face_up() const
      {
        return e_face_up;
      }

      /** Centre of the cutter face in reference placement. */
      const Point<dim> &
      face_center() const
      {
        return face_centre;
      }

      /** The meridional profile. */
      const ConvexPolygon &
      profile() const
      {
        return meridian;
      }

      /**
       * The wedge of built-up crushed rock in the profile plane (a, s), or
       * nullptr without build-up.
       */
      const ConvexPolygon *
      build_up() const
      {
        return build_up_wedge.get();
      }

      /**
       * Half the width of the groove the cutter cuts at its depth of cut:
       * the largest lateral extent of the cutter below the original surface
       * (3D); 0 in 2D.
       */
      double
      groove_half_width(const double depth_of_cut) const;

    private:
      /** World coordinates of profile point (a, s) in the cutting plane. */
      Point<dim>
      profile_to_world(const Point<2> &as) const;

      /** The wedge of crushed rock for 'Build-up thickness' > 0. */
      void
      set_up_build_up(const CutterParameters &parameters);

      ConvexPolygon                  meridian;
      std::unique_ptr<ConvexPolygon> build_up_wedge;
      Tensor<1, dim>                 e_cut;
      Tensor<1, dim>                 e_axis;
      Tensor<1, dim>                 e_face_up;
      Point<dim>                     face_centre;
      double                         radius;
      double                         thickness;
      double                         chamfer_axial;
      double                         chamfer_radial;
    };
  } // namespace geometry
} // namespace rockcut

#endif
