#include <rockcut/explicit/cutter_parts.h>

#include <cmath>

namespace rockcut
{
  namespace explicit_dynamics
  {
    std::string
    cutter_part_name(const unsigned int part)
    {
      static const std::array<std::string, n_cutter_parts> names = {
        {"face", "chamfer", "flank", "corner"}};
      return names.at(part);
    }

    template <int dim>
    CutterPartSorter<dim>::CutterPartSorter(const Tensor<1, dim> &axis,
                                            const Tensor<1, dim> &face_up,
                                            const double          chamfer_angle)
      : axis(axis)
      , face_up(face_up)
      , chamfer_angle(chamfer_angle)
    {}

    template <int dim>
    unsigned int
    CutterPartSorter<dim>::part(const Tensor<1, dim> &normal) const
    {
      const double         along  = -(normal * axis);
      const Tensor<1, dim> radial = normal + along * axis;
      const double         alpha  = std::atan2(radial.norm(), along);
      const double         right  = 0.5 * M_PI;
      if (!(chamfer_angle > 0))
        return alpha < 0.5 * right ? 0 : 2;
      if (alpha < 0.5 * chamfer_angle)
        return 0;
      return alpha < 0.5 * (chamfer_angle + right) ? 1 : 2;
    }

    template <int dim>
    double
    CutterPartSorter<dim>::profile_angle(const unsigned int part) const
    {
      return part == 0 ? 0.0 : part == 2 ? 0.5 * M_PI : chamfer_angle;
    }

    template <int dim>
    Tensor<1, dim>
    CutterPartSorter<dim>::nominal_normal(const unsigned int part) const
    {
      const double alpha = profile_angle(part);
      return -std::cos(alpha) * axis - std::sin(alpha) * face_up;
    }

    template <int dim>
    Tensor<1, dim>
    CutterPartSorter<dim>::up_tangent(const unsigned int part) const
    {
      const double alpha = profile_angle(part);
      return -std::sin(alpha) * axis + std::cos(alpha) * face_up;
    }

    template <int dim>
    CutterPartForces<dim> &
    CutterPartForces<dim>::operator+=(const CutterPartForces &other)
    {
      for (unsigned int k = 0; k < n_cutter_parts; ++k)
        force[k] += other.force[k];
      return *this;
    }

    template <int dim>
    CutterPartForces<dim> &
    CutterPartForces<dim>::operator*=(const double factor)
    {
      for (Tensor<1, dim> &f : force)
        f *= factor;
      return *this;
    }

    template <int dim>
    CutterPartForces<dim>
    CutterPartForces<dim>::sum(const MPI_Comm comm) const
    {
      CutterPartForces total;
      for (unsigned int k = 0; k < n_cutter_parts; ++k)
        total.force[k] = Utilities::MPI::sum(force[k], comm);
      return total;
    }

    template <int dim>
    double
    interface_angle(const CutterPartSorter<dim> &sorter,
                    const unsigned int           part,
                    const Tensor<1, dim>        &force_on_rock)
    {
      // The cutter pushes the rock along its outward normal; the rock's
      // friction on the cutter is -force_on_rock's tangential part.
      const double pressing = force_on_rock * sorter.nominal_normal(part);
      const double sliding  = -force_on_rock * sorter.up_tangent(part);
      return std::atan2(sliding, pressing) * 180 / M_PI;
    }

    template class CutterPartSorter<2>;
    template class CutterPartSorter<3>;
    template struct CutterPartForces<2>;
    template struct CutterPartForces<3>;
    template double
    interface_angle(const CutterPartSorter<2> &,
                    const unsigned int,
                    const Tensor<1, 2> &);
    template double
    interface_angle(const CutterPartSorter<3> &,
                    const unsigned int,
                    const Tensor<1, 3> &);
  } // namespace explicit_dynamics
} // namespace rockcut
