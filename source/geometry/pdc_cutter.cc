#include <rockcut/geometry/pdc_cutter.h>
#include <rockcut/parameters/declare_entry.h>
#include <rockcut/parameters/input_error.h>
#include <rockcut/parameters/units.h>

#include <cmath>
#include <limits>

namespace rockcut
{
  namespace geometry
  {
    namespace
    {
      using units::Quantity;
      using units::QuantityPattern;
      const double degree = M_PI / 180;
    } // namespace

    void
    CutterParameters::declare(ParameterHandler &prm)
    {
      prm.enter_subsection("Cutter");
      declare_entry(prm,
                    "Diameter",
                    "16 mm",
                    QuantityPattern(Quantity::length, 0, 0.1, true),
                    "Cutter diameter (phi_c). Unit: length (m, mm, in; a "
                    "bare number is m).");
      declare_entry(prm,
                    "Thickness",
                    "3 mm",
                    QuantityPattern(Quantity::length, 0, 0.1, true),
                    "Thickness d of the full-section portion of the "
                    "cutter, along its axis. Unit: length.");
      declare_entry(
        prm,
        "Chamfer size",
        "0.016 in",
        QuantityPattern(Quantity::length, 0, 0.01),
        "Chamfer size ch: the chamfer's leg measured along the cutter axis. 0 "
        "gives a sharp cutter. Must be smaller than the thickness. Unit: "
        "length.");
      declare_entry(
        prm,
        "Chamfer angle",
        "45 deg",
        QuantityPattern(Quantity::angle, 10 * degree, 80 * degree),
        "Angle between the chamfer and the cutter face; the chamfer's radial "
        "leg is ch/tan(angle). Unit: angle (deg, rad; a bare number is deg).");
      declare_entry(
        prm,
        "Back rake angle",
        "20 deg",
        QuantityPattern(Quantity::angle, 0, 60 * degree, false, true),
        "Back-rake angle theta, between the vertical and the cutter face, in "
        "[0, 60) deg. The face looks forward and down. Unit: angle.");
      declare_entry(
        prm,
        "Depth of cut",
        "0.05 in",
        QuantityPattern(Quantity::length, 0, 0.05, true),
        "Depth of cut (DOC) below the original rock surface, measured from "
        "the cutter's lowest point, which is the lowest chamfer edge for "
        "back-rake below 90 deg minus the chamfer angle. Must be smaller than "
        "the sample height. Unit: length.");
      declare_entry(
        prm,
        "Cut direction",
        "0 deg",
        QuantityPattern(Quantity::angle, -180 * degree, 180 * degree),
        "Azimuth of the cutting direction in the horizontal x-z plane, from "
        "+x towards +z. In 2D only 0 (+x) and 180 deg (-x) are allowed. Unit: "
        "angle.");
      declare_entry(prm,
                    "Cut length",
                    "2 mm",
                    QuantityPattern(Quantity::length, 0, 1.0),
                    "Horizontal travel of the cutter after indentation. "
                    "Unit: length.");
      declare_entry(
        prm,
        "Initial position",
        "3 mm",
        QuantityPattern(Quantity::length, -1.0, 1.0),
        "x coordinate of the cutter's lowest point where it indents (the "
        "sample spans x in [0, length]). A negative value starts the cutter "
        "beside the sample, so that it indents in the fluid and then cuts into "
        "the face x = 0, as in a single-cutter test (add 'left' to "
        "'Contact/Contact boundaries'). Unit: length.");
      declare_entry(
        prm,
        "Edge radius",
        "0.02 mm",
        QuantityPattern(Quantity::length, 0, 1e-3),
        "Radius to which all edges of the cutter (face, chamfer and barrel "
        "edges) are rounded, as an edge hone. It keeps the contact normal "
        "continuous; 0 gives sharp edges. Must be below half the shortest "
        "edge of the profile. Unit: length.");
      declare_entry(
        prm,
        "Build-up thickness",
        "0 mm",
        QuantityPattern(Quantity::length, 0, 2e-3),
        "Crushed rock built up on the cutter face (2D only): a rigid wedge "
        "moving with the cutter, on the face from the cutting edge (the "
        "lowest point), where it is thin, to the face point at the original "
        "surface, where it is this thick along the face normal. Its front is "
        "a more negative rake face; the rock meets the union of cutter and "
        "wedge. The DEM keeps such material ahead of the cutter, while "
        "element erosion removes it. 0: none. Unit: length.");
      declare_entry(
        prm,
        "Pre-cut groove",
        "false",
        Patterns::Bool(),
        "Start the cut at the end of a groove that the cutter has already cut "
        "from the sample's face x = 0 to 'Initial position': the cells with "
        "a vertex in the region the cutter's profile swept on its way there "
        "are removed before the first step, leave no crushed rock and do not "
        "count as cut. The rock below the depth of cut then has no free face "
        "behind it, as in a cut that entered the rock long before (the face "
        "x = 0 is one). The cutter starts at the depth, with no indentation, "
        "and the groove band reaches back to x = 0. Cut direction 0 deg and "
        "the explicit engine only. No unit.");
      declare_entry(prm,
                    "Lateral position",
                    "0 mm",
                    QuantityPattern(Quantity::length, -1.0, 1.0),
                    "z coordinate of the plane of the cutter axis (3D; "
                    "the sample spans z in [-width/2, width/2]). Unit: "
                    "length.");
      prm.leave_subsection();
    }

    void
    CutterParameters::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Cutter");
      const auto length = [&](const char *name) {
        return units::parse_quantity(prm.get(name), Quantity::length);
      };
      const auto angle = [&](const char *name) {
        return units::parse_quantity(prm.get(name), Quantity::angle);
      };
      diameter           = length("Diameter");
      thickness          = length("Thickness");
      chamfer_size       = length("Chamfer size");
      chamfer_angle      = angle("Chamfer angle");
      back_rake_angle    = angle("Back rake angle");
      depth_of_cut       = length("Depth of cut");
      cut_direction      = angle("Cut direction");
      cut_length         = length("Cut length");
      initial_position   = length("Initial position");
      lateral_position   = length("Lateral position");
      pre_cut_groove     = prm.get_bool("Pre-cut groove");
      edge_radius        = length("Edge radius");
      build_up_thickness = length("Build-up thickness");
      prm.leave_subsection();

      require(chamfer_size < thickness,
              "Cutter/Chamfer size",
              "the chamfer (" +
                units::format_quantity(chamfer_size, Quantity::length) +
                ") must be smaller than the cutter thickness (" +
                units::format_quantity(thickness, Quantity::length) +
                "); reduce 'Chamfer size' or increase 'Thickness'");
      const double chamfer_length = chamfer_size / std::sin(chamfer_angle);
      require(chamfer_size == 0 || 2 * edge_radius < chamfer_length,
              "Cutter/Edge radius",
              "the edge radius must be below half the chamfer's length (" +
                units::format_quantity(chamfer_length / 2, Quantity::length) +
                "); reduce 'Edge radius'");
      require(2 * edge_radius < thickness,
              "Cutter/Edge radius",
              "the edge radius must be below half the thickness");
      require(chamfer_size / std::tan(chamfer_angle) < diameter / 2,
              "Cutter/Chamfer size",
              "the chamfer's radial leg ch/tan(angle) exceeds the cutter "
              "radius; reduce 'Chamfer size' or increase 'Chamfer angle'");
    }

    ConvexPolygon::ConvexPolygon(const std::vector<Point<2>> &vertices,
                                 const double                 corner_radius)
      : radius(corner_radius)
    {
      std::vector<Point<2>> unique;
      for (const Point<2> &v : vertices)
        if (unique.empty() || v.distance(unique.back()) > 1e-15)
          unique.push_back(v);
      if (unique.size() > 1 && unique.front().distance(unique.back()) < 1e-15)
        unique.pop_back();
      // Inset every edge by the radius; the new corners are the
      // intersections of consecutive inset edges.
      const unsigned int        n = unique.size();
      std::vector<Tensor<1, 2>> normal(n);
      std::vector<double>       offset(n);
      for (unsigned int i = 0; i < n; ++i)
        {
          const Tensor<1, 2> edge = unique[(i + 1) % n] - unique[i];
          normal[i] = Tensor<1, 2>({edge[1], -edge[0]}) / edge.norm();
          offset[i] = normal[i] * unique[i] - radius;
        }
      for (unsigned int i = 0; i < n; ++i)
        {
          const unsigned int  k = (i + n - 1) % n;
          const Tensor<1, 2> &a = normal[k], &b = normal[i];
          const double        det = a[0] * b[1] - a[1] * b[0];
          corners.emplace_back((offset[k] * b[1] - a[1] * offset[i]) / det,
                               (a[0] * offset[i] - offset[k] * b[0]) / det);
        }
    }

    std::vector<Point<2>>
    ConvexPolygon::corner_apexes() const
    {
      std::vector<Point<2>> apexes;
      const unsigned int    n = corners.size();
      for (unsigned int i = 0; i < n; ++i)
        {
          const auto normal = [&](const unsigned int j) {
            const Tensor<1, 2> edge = corners[(j + 1) % n] - corners[j];
            return Tensor<1, 2>({edge[1], -edge[0]}) / edge.norm();
          };
          const Tensor<1, 2> bisector = normal((i + n - 1) % n) + normal(i);
          apexes.push_back(corners[i] + radius * bisector / bisector.norm());
        }
      return apexes;
    }

    SurfaceProjection<2>
    ConvexPolygon::project(const Point<2> &x) const
    {
      SurfaceProjection<2> best;
      double               best_distance = std::numeric_limits<double>::max();
      double               max_plane_distance = -best_distance;
      Tensor<1, 2>         best_edge_normal;
      const unsigned int   n = corners.size();
      for (unsigned int i = 0; i < n; ++i)
        {
          const Point<2>    &a      = corners[i];
          const Point<2>    &b      = corners[(i + 1) % n];
          const Tensor<1, 2> edge   = b - a;
          const double       length = edge.norm();
          const Tensor<1, 2> outward({edge[1] / length, -edge[0] / length});
          const double       t =
            std::min(1.0, std::max(0.0, (x - a) * edge / (length * length)));
          const Point<2> foot     = a + t * edge;
          const double   distance = x.distance(foot);
          max_plane_distance = std::max(max_plane_distance, (x - a) * outward);
          if (distance < best_distance)
            {
              best_distance      = distance;
              best.closest_point = foot;
              best_edge_normal   = outward;
            }
        }
      const bool inside    = max_plane_distance <= 0;
      best.signed_distance = inside ? -best_distance : best_distance;
      if (inside || best_distance < 1e-14)
        best.normal = best_edge_normal;
      else
        best.normal = (x - best.closest_point) / best_distance;
      // The rounded polygon's boundary lies the radius further out.
      best.signed_distance -= radius;
      best.closest_point += radius * best.normal;
      return best;
    }

    namespace
    {
      /** The meridional profile of the cutter, counter-clockwise in (a, s). */
      std::vector<Point<2>>
      cutter_profile(const CutterParameters &p)
      {
        const double R   = p.diameter / 2;
        const double c_a = p.chamfer_size;
        const double c_r = p.chamfer_size / std::tan(p.chamfer_angle);
        const double d   = p.thickness;
        return {Point<2>(0, -R + c_r),
                Point<2>(c_a, -R),
                Point<2>(d, -R),
                Point<2>(d, R),
                Point<2>(c_a, R),
                Point<2>(0, R - c_r)};
      }

      template <int dim>
      Tensor<1, dim>
      horizontal_direction(const double azimuth)
      {
        Tensor<1, dim> e;
        e[0] = std::cos(azimuth);
        if (dim == 3)
          e[2] = std::sin(azimuth);
        return e;
      }
    } // namespace

    template <int dim>
    PDCCutter<dim>::PDCCutter(const CutterParameters &p)
      : meridian(cutter_profile(p), p.edge_radius)
      , radius(p.diameter / 2)
      , thickness(p.thickness)
      , chamfer_axial(p.chamfer_size)
      , chamfer_radial(p.chamfer_size / std::tan(p.chamfer_angle))
    {
      Tensor<1, dim> e_up;
      e_up[1] = 1;
      e_cut   = horizontal_direction<dim>(p.cut_direction);
      e_axis  = -std::cos(p.back_rake_angle) * e_cut +
               std::sin(p.back_rake_angle) * e_up;
      e_face_up = std::sin(p.back_rake_angle) * e_cut +
                  std::cos(p.back_rake_angle) * e_up;

      // Place the lowest point at the origin: the radius below the lowest
      // corner centre. A profile point (a, s) in the cutting plane has height
      // a sin(theta) + s cos(theta).
      Point<2> lowest = meridian.vertices().front();
      for (const Point<2> &v : meridian.vertices())
        if (v[0] * e_axis[1] + v[1] * e_face_up[1] <
            lowest[0] * e_axis[1] + lowest[1] * e_face_up[1] - 1e-15)
          lowest = v;
      face_centre = Point<dim>(-(lowest[0] * e_axis + lowest[1] * e_face_up));
      face_centre[1] += p.edge_radius;
      set_up_build_up(p);
    }

    template <int dim>
    void
    PDCCutter<dim>::set_up_build_up(const CutterParameters &p)
    {
      if (dim != 2 || p.build_up_thickness <= 0)
        return;
      // The world placement puts the lowest point of the rounded profile at
      // the origin and the original surface at the depth of cut. The wedge
      // lies on the face from the lowest point, where it is thin, to the
      // face point at the original surface, where it is t thick along the
      // face normal: its front is the new, more negative rake face.
      const Tensor<1, dim> rel_lowest = -face_centre;
      const Point<2>       lowest(rel_lowest * e_axis, rel_lowest * e_face_up);
      const double   s_top = (p.depth_of_cut - face_centre[1]) / e_face_up[1];
      const Point<2> top(0, std::max(s_top, meridian.vertices().front()[1]));
      const Point<2> forward(-p.build_up_thickness, top[1]);
      std::vector<Point<2>> wedge = {lowest, forward, top};
      const double area = 0.5 * ((forward - lowest)[0] * (top - lowest)[1] -
                                 (forward - lowest)[1] * (top - lowest)[0]);
      if (area < 0)
        std::swap(wedge[1], wedge[2]);
      const double perimeter = (forward - lowest).norm() +
                               (top - forward).norm() + (lowest - top).norm();
      // The corners are rounded like the cutter's edges, at most to half
      // the radius of the inscribed circle.
      const double inscribed = 2 * std::abs(area) / perimeter;
      build_up_wedge         = std::make_unique<ConvexPolygon>(
        wedge, std::min(p.edge_radius, 0.5 * inscribed));
    }

    template <int dim>
    Point<dim>
    PDCCutter<dim>::profile_to_world(const Point<2> &as) const
    {
      return face_centre + as[0] * e_axis + as[1] * e_face_up;
    }

    template <int dim>
    SurfaceProjection<dim>
    PDCCutter<dim>::project_reference(const Point<dim> &x) const
    {
      const Tensor<1, dim> rel = x - face_centre;
      const double         a   = rel * e_axis;
      Tensor<1, dim>       e_s = e_face_up;
      double               s   = rel * e_face_up;
      if (dim == 3)
        {
          // Solid of revolution: measure s as the distance from the axis.
          const Tensor<1, dim> radial = rel - a * e_axis;
          const double         r      = radial.norm();
          if (r > 1e-14 * radius)
            e_s = radial / r;
          s = r;
        }
      SurfaceProjection<2> p2 = meridian.project(Point<2>(a, s));
      if (build_up_wedge)
        {
          const SurfaceProjection<2> on_wedge =
            build_up_wedge->project(Point<2>(a, s));
          if (on_wedge.signed_distance < p2.signed_distance)
            p2 = on_wedge;
        }
      SurfaceProjection<dim> p;
      p.signed_distance = p2.signed_distance;
      p.normal          = p2.normal[0] * e_axis + p2.normal[1] * e_s;
      p.closest_point =
        face_centre + p2.closest_point[0] * e_axis + p2.closest_point[1] * e_s;
      return p;
    }

    template <int dim>
    BoundingBox<dim>
    PDCCutter<dim>::reference_bounding_box() const
    {
      // The union of the boxes of the face and back disks (full radius), or
      // of the profile vertices in 2D.
      Point<dim> lower, upper;
      for (unsigned int d = 0; d < dim; ++d)
        {
          lower[d] = std::numeric_limits<double>::max();
          upper[d] = -lower[d];
        }
      for (const Point<2> &v : meridian.vertices())
        {
          const Point<dim> c = profile_to_world(Point<2>(v[0], 0));
          for (unsigned int d = 0; d < dim; ++d)
            {
              const double half =
                dim == 2 ?
                  std::abs(v[1] * e_face_up[d]) :
                  radius * std::sqrt(std::max(0.0, 1 - e_axis[d] * e_axis[d]));
              lower[d] = std::min(lower[d], c[d] - half);
              upper[d] = std::max(upper[d], c[d] + half);
            }
        }
      for (unsigned int d = 0; d < dim; ++d)
        {
          lower[d] -= meridian.corner_radius();
          upper[d] += meridian.corner_radius();
        }
      return BoundingBox<dim>(std::make_pair(lower, upper));
    }

    template <int dim>
    double
    PDCCutter<dim>::groove_half_width(const double depth_of_cut) const
    {
      if (dim == 2)
        return 0;
      // Disks of the solid of revolution at axial positions a: the lateral
      // half-extent of the part of a disk below height depth_of_cut.
      double result = 0;
      for (unsigned int k = 0; k <= 400; ++k)
        {
          const double a = thickness * k / 400.0;
          // Radius of the profile at axial position a.
          const double rho =
            a < chamfer_axial ?
              radius - chamfer_radial * (1 - a / chamfer_axial) :
              radius;
          const double centre_height = profile_to_world(Point<2>(a, 0))[1];
          const double sin_phi =
            (centre_height - depth_of_cut) / (rho * e_face_up[1]);
          if (sin_phi <= 0)
            result = std::max(result, rho);
          else if (sin_phi < 1)
            result = std::max(result, rho * std::sqrt(1 - sin_phi * sin_phi));
        }
      return result;
    }

    template <int dim>
    std::vector<Point<dim>>
    PDCCutter<dim>::reference_corners() const
    {
      std::vector<Point<dim>> points;
      if (dim != 2)
        return points;
      std::vector<Point<2>> apexes = meridian.corner_apexes();
      if (build_up_wedge)
        for (const Point<2> &p : build_up_wedge->corner_apexes())
          apexes.push_back(p);
      for (const Point<2> &as : apexes)
        {
          const Point<dim> x = profile_to_world(as);
          // Keep the corners on the surface of the union (a wedge corner
          // inside the cutter is not a corner of the body).
          if (project_reference(x).signed_distance > -1e-9)
            points.push_back(x);
        }
      return points;
    }

    template class PDCCutter<2>;
    template class PDCCutter<3>;
  } // namespace geometry
} // namespace rockcut
