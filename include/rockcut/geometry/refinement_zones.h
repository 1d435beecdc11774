// Where the a priori refinement goes: the groove band swept by the
// obstacle and the zone of its first contact.
#ifndef rockcut_geometry_refinement_zones_h
#define rockcut_geometry_refinement_zones_h

#include <rockcut/geometry/obstacle_setup.h>
#include <rockcut/geometry/rock_sample.h>

#include <vector>

namespace rockcut
{
  namespace geometry
  {
    /**
     * Half the width (z) of the groove an obstacle cuts at the given depth:
     * the cutter's lateral extent below the surface, the chord of a sphere,
     * or the punch's half-length. 0 in 2D.
     */
    template <int dim>
    double
    groove_half_width(const Obstacle<dim> &obstacle, const double depth);

    /**
     * The refinement zones for a run: the groove band (from "Band depth
     * margin" below the depth up to the surface, along the whole path with
     * "Band margin" around it) refined "Groove refinement levels" times, and
     * a box of half-size "Contact refinement radius" around the first
     * contact refined "Contact refinement levels" more times, and, with
     * "Floor refinement levels" > 0, the strip of "Floor band
     * half-thickness" about the depth of cut along the band refined that
     * many more times.
     */
    template <int dim>
    std::vector<RefinementZone<dim>>
    make_refinement_zones(const MeshRefinementParameters &refinement,
                          const ObstaclePath<dim>        &path,
                          const Obstacle<dim>            &obstacle);
  } // namespace geometry
} // namespace rockcut

#endif
