// The cutter's contact force split by the part of the cutter it acts on.
#ifndef rockcut_explicit_cutter_parts_h
#define rockcut_explicit_cutter_parts_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <string>

namespace rockcut
{
  namespace explicit_dynamics
  {
    using namespace dealii;

    /**
     * The parts of a PDC cutter's profile a contact presses on: the face,
     * the chamfer, the flank below it (the cylinder's side), and the
     * corners' springs (CornerContact), which act at the rounded edges.
     */
    enum class CutterPart : unsigned int
    {
      face    = 0,
      chamfer = 1,
      flank   = 2,
      corner  = 3
    };

    /** The number of CutterPart values. */
    constexpr unsigned int n_cutter_parts = 4;

    /** The name of @p part for output ("face", ...). */
    std::string
    cutter_part_name(const unsigned int part);

    /**
     * Sorts the cutter's outward normals by part. In the profile the
     * normal of the face is -a (a the axis from the face into the body),
     * the chamfer's is turned from it by the chamfer angle towards the
     * flank's, whose normal is radial. A normal at the profile angle
     * alpha = atan2(|n_r|, -n . a) (n_r its part normal to the axis)
     * belongs to the part whose nominal angle (0, the chamfer angle,
     * 90 deg) is nearest; without a chamfer, to the face below 45 deg.
     * The rounded corners' normals sweep between them and go to the
     * nearer part.
     */
    template <int dim>
    class CutterPartSorter
    {
    public:
      /**
       * For the cutter with axis @p axis and up-vector in the face
       * @p face_up (unit vectors) and chamfer angle @p chamfer_angle (rad;
       * 0 without a chamfer).
       */
      CutterPartSorter(const Tensor<1, dim> &axis,
                       const Tensor<1, dim> &face_up,
                       const double          chamfer_angle);

      /** The part of the outward normal @p normal. */
      unsigned int
      part(const Tensor<1, dim> &normal) const;

      /**
       * The nominal outward normal of the lower profile's @p part in the
       * cutting plane (the corners': the chamfer's, or the face's).
       */
      Tensor<1, dim>
      nominal_normal(const unsigned int part) const;

      /**
       * The unit tangent of @p part in the cutting plane pointing up its
       * profile (towards the face's top): the direction a chip slides.
       */
      Tensor<1, dim>
      up_tangent(const unsigned int part) const;

    private:
      /**
       * The nominal profile angle of @p part: 0 (face), the chamfer angle
       * (chamfer and corners), 90 deg (flank).
       */
      double
      profile_angle(const unsigned int part) const;

      Tensor<1, dim> axis, face_up;
      double         chamfer_angle;
    };

    /**
     * The obstacle's force on the rock summed by cutter part (N/m in 2D),
     * as ContactTotals::force is in total.
     */
    template <int dim>
    struct CutterPartForces
    {
      std::array<Tensor<1, dim>, n_cutter_parts> force;

      /** Add @p f to part @p part. */
      void
      add(const unsigned int part, const Tensor<1, dim> &f)
      {
        force[part] += f;
      }

      /** Add @p other part by part. */
      CutterPartForces &
      operator+=(const CutterPartForces &other);

      /** Scale every part by @p factor. */
      CutterPartForces &
      operator*=(const double factor);

      /** The sum over the ranks of @p comm (collective). */
      CutterPartForces
      sum(const MPI_Comm comm) const;
    };

    /**
     * The interface angle of a part, deg: the angle of the cutter's
     * resultant on it from its nominal inward normal, positive when its
     * tangential part pushes the cutter up the part (the rock slides up,
     * as a chip does on the face). Detournay and Defourny's sharp cutter
     * has the friction angle atan(mu) on the face; the angle's size is
     * at most atan(mu) where every contact of the part slides on one
     * plane.
     */
    template <int dim>
    double
    interface_angle(const CutterPartSorter<dim> &sorter,
                    const unsigned int           part,
                    const Tensor<1, dim>        &force_on_rock);
  } // namespace explicit_dynamics
} // namespace rockcut

#endif
