#include <rockcut/geometry/refinement_zones.h>

#include <algorithm>
#include <cmath>

namespace rockcut
{
  namespace geometry
  {
    template <int dim>
    double
    groove_half_width(const Obstacle<dim> &obstacle, const double depth)
    {
      if (dim == 2)
        return 0;
      if (const auto *cutter = dynamic_cast<const PDCCutter<dim> *>(&obstacle))
        return cutter->groove_half_width(depth);
      // Sphere chord or punch half-length: the lateral extent of the
      // reference bounding box limited by the chord at the given depth.
      const auto box = obstacle.reference_bounding_box().get_boundary_points();
      const double half = (box.second[dim - 1] - box.first[dim - 1]) / 2;
      if (dynamic_cast<const SphereObstacle<dim> *>(&obstacle) != nullptr)
        return std::sqrt(std::max(0.0, depth * (2 * half - depth)));
      return half;
    }

    template <int dim>
    std::vector<RefinementZone<dim>>
    make_refinement_zones(const MeshRefinementParameters &refinement,
                          const ObstaclePath<dim>        &path,
                          const Obstacle<dim>            &obstacle)
    {
      const double     half_width = groove_half_width(obstacle, path.depth());
      const Point<dim> start      = path.start();
      const Point<dim> end(start + path.length() * path.direction());

      Point<dim> band_low, band_high;
      for (unsigned int d = 0; d < dim; ++d)
        {
          band_low[d]  = std::min(start[d], end[d]);
          band_high[d] = std::max(start[d], end[d]);
        }
      const double margin = refinement.band_margin;
      band_low[0] -= margin;
      band_high[0] += margin;
      if (refinement.band_from_front)
        band_low[0] = std::min(band_low[0], 0.0);
      band_low[1]  = -(path.depth() + refinement.band_depth_margin);
      band_high[1] = 0;
      if (dim == 3)
        {
          band_low[2] -= half_width + margin;
          band_high[2] += half_width + margin;
        }

      const double r           = refinement.contact_radius;
      Point<dim>   contact_low = start, contact_high = start;
      for (unsigned int d = 0; d < dim; ++d)
        {
          contact_low[d] -= r;
          contact_high[d] += r;
        }
      contact_low[1]  = -(path.depth() + r);
      contact_high[1] = 0;
      if (dim == 3)
        {
          contact_low[2] -= half_width;
          contact_high[2] += half_width;
        }

      // The floor strip: the band's extent along the path, at the depth.
      Point<dim> floor_low = band_low, floor_high = band_high;
      floor_low[1]  = -(path.depth() + refinement.floor_half_thickness);
      floor_high[1] = -(path.depth() - refinement.floor_half_thickness);

      std::vector<RefinementZone<dim>> zones = {
        {BoundingBox<dim>(std::make_pair(band_low, band_high)),
         refinement.groove_levels},
        {BoundingBox<dim>(std::make_pair(contact_low, contact_high)),
         refinement.groove_levels + refinement.contact_levels}};
      if (refinement.floor_levels > 0)
        zones.push_back(
          {BoundingBox<dim>(std::make_pair(floor_low, floor_high)),
           refinement.groove_levels + refinement.floor_levels});
      return zones;
    }

    template double
    groove_half_width<2>(const Obstacle<2> &, const double);
    template double
    groove_half_width<3>(const Obstacle<3> &, const double);
    template std::vector<RefinementZone<2>>
    make_refinement_zones<2>(const MeshRefinementParameters &,
                             const ObstaclePath<2> &,
                             const Obstacle<2> &);
    template std::vector<RefinementZone<3>>
    make_refinement_zones<3>(const MeshRefinementParameters &,
                             const ObstaclePath<3> &,
                             const Obstacle<3> &);
  } // namespace geometry
} // namespace rockcut
