#include <rockcut/geometry/exposed_surface.h>

namespace rockcut
{
  namespace geometry
  {
    template <int dim>
    ExposedSurface<dim>::ExposedSurface(
      const std::set<types::boundary_id> &boundaries)
      : boundaries(boundaries)
    {}

    template <int dim>
    void
    ExposedSurface<dim>::set_eroded_flags(const std::vector<char> *flags)
    {
      eroded = flags;
    }

    template <int dim>
    void
    ExposedSurface<dim>::set_vented_flags(const std::vector<char> *flags)
    {
      vented = flags;
    }

    template class ExposedSurface<2>;
    template class ExposedSurface<3>;
  } // namespace geometry
} // namespace rockcut
