// The cutter's force split by part (CutterPartSorter, interface_angle), on
// a 16 mm PDC cutter with a 0.4 mm x 45 deg chamfer and sharp edges at 10,
// 20 and 30 deg back-rake. Checks:
//  - the outward normal the cutter's exact projection returns at points
//    in front of the face's centre, of the chamfer's middle and below the
//    flank sorts into the face, the chamfer and the flank;
//  - a force pressing along a part's nominal normal N with a tangential
//    part T up the part (the rock sliding up it, on the cutter) has the
//    interface angle atan(T/N): +atan(mu) sliding up, -atan(mu) sliding
//    down, 0 without friction (1e-12);
//  - Detournay and Defourny's sharp cutter: with the chip sliding up the
//    face at Coulomb's limit the cut's force components have
//    Fn/Fc = tan(theta + atan(mu)) (1e-12), and the sorter's nominal
//    chamfer has Fn/Fc = tan(theta + chamfer angle) without friction.
#include <rockcut/explicit/cutter_parts.h>
#include <rockcut/geometry/pdc_cutter.h>

#include <cmath>

#include "rockcut_tests.h"

using namespace rockcut;
using namespace rockcut::explicit_dynamics;

namespace
{
  const double mm = 1e-3, mu = 0.4;

  geometry::CutterParameters
  cutter_parameters(const double back_rake_deg)
  {
    geometry::CutterParameters p;
    p.diameter        = 16 * mm;
    p.thickness       = 3 * mm;
    p.chamfer_size    = 0.4 * mm;
    p.chamfer_angle   = M_PI / 4;
    p.back_rake_angle = back_rake_deg * M_PI / 180;
    p.edge_radius     = 0;
    return p;
  }

  /** The cut's force components of the force on the rock @p f. */
  std::pair<double, double>
  cutting_and_normal(const Tensor<1, 2> &f)
  {
    return {f[0], -f[1]};
  }

  void
  check_cutter(rockcut_tests::Log &log, const double back_rake_deg)
  {
    const geometry::CutterParameters p = cutter_parameters(back_rake_deg);
    const geometry::PDCCutter<2>     cutter(p);
    const CutterPartSorter<2> sorter(cutter.axis(), cutter.face_up(), M_PI / 4);
    const std::string         label =
      "back-rake " + std::to_string(int(back_rake_deg)) + " deg: ";
    const Tensor<1, 2> &a = cutter.axis(), &t = cutter.face_up();
    const double        R = 0.5 * p.diameter;
    // The chamfer's middle: half its axial leg ch and its radial leg
    // ch / tan(45 deg) from the face's lowest point.
    const Point<2> face = cutter.face_center() - 0.05 * mm * a;
    const Point<2> chamfer =
      cutter.face_center() + 0.2 * mm * a + (-R + 0.2 * mm) * t +
      0.05 * mm * (-std::cos(M_PI / 4) * a - std::sin(M_PI / 4) * t);
    const Point<2> flank =
      cutter.face_center() + 1.5 * mm * a + (-R - 0.05 * mm) * t;
    const Point<2>    points[3] = {face, chamfer, flank};
    const char *const names[3]  = {"face", "chamfer", "flank"};
    for (unsigned int k = 0; k < 3; ++k)
      log.check(label + "a point off the " + names[k] + " sorts to it",
                sorter.part(cutter.project_reference(points[k]).normal) == k);
    for (unsigned int k = 0; k < 3; ++k)
      for (const double slide : {mu, -mu, 0.0})
        {
          const Tensor<1, 2> on_rock =
            sorter.nominal_normal(k) - slide * sorter.up_tangent(k);
          log.check_relative(label + names[k] + " interface angle, T/N " +
                               rockcut_tests::rounded(slide),
                             interface_angle(sorter, k, on_rock) * M_PI / 180,
                             std::atan(slide),
                             1e-12);
        }
    const double theta = back_rake_deg * M_PI / 180;
    const auto   sliding =
      cutting_and_normal(sorter.nominal_normal(0) - mu * sorter.up_tangent(0));
    log.check_relative(label + "face sliding: Fn/Fc = tan(theta + atan(mu))",
                       sliding.second / sliding.first,
                       std::tan(theta + std::atan(mu)),
                       1e-12);
    const auto chamfer_force = cutting_and_normal(sorter.nominal_normal(1));
    log.check_relative(label + "chamfer: Fn/Fc = tan(theta + 45 deg)",
                       chamfer_force.second / chamfer_force.first,
                       std::tan(theta + M_PI / 4),
                       1e-12);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log               log;
  for (const double back_rake : {10.0, 20.0, 30.0})
    check_cutter(log, back_rake);
  return log.exit_code();
}
