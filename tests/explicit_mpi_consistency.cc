// The explicit engine on 2 ranks against 1 rank. Each case runs on
// MPI_COMM_WORLD (2 ranks) and on a communicator holding rank 0 alone;
// the partition changes the order in which the ghost contributions of the
// nodal forces are summed (and the order of the force sums), so the runs
// differ by round-off, which the dynamics then carries along:
//  - a slow elastic-plastic indentation without erosion under 10 MPa
//    confinement: the records' forces agree within 1e-9 of the largest
//    force;
//  - the same with local damping 0.8: its sign(v) switches where a
//    velocity crosses zero, and a switch that round-off moves by a step
//    changes a force by beta |F| for that step, so the runs part at about
//    2e-3 of the largest force; they must agree within 1e-2 (a partition
//    bug, such as a ghost force counted twice, is of order one);
//  - a 1 mm eroding cut of prm/paper_fem_2d.prm (damage, erosion,
//    friction, pressure, mass scaling; the softening and the local
//    damping off: the crack cascades of the one and the sign(v) of the
//    other turn round-off into different cracks, 15 % apart in force; the
//    tension cut-off over a fixed 0.15 mm: with the shipped crack band
//    this 1 mm removes nothing, and started 0.4 mm later its undamped
//    cracks part too, 18 % apart) at
//    2 m/s: the same
//    cells fail, each within one record of the other run (eroded volumes
//    within 1e-9, relative, of the other run's volumes one record before
//    and after: a failure threshold crossed within round-off may move by
//    one record); the forces agree within 1e-3 of the largest force (a
//    partition bug shows as a different eroded set or an O(1) force
//    difference), without the corner contact (Solver/Explicit/Corner
//    contact) and without the crushed particles;
//  - the same cut with the crushed particles (on in the shipped file):
//    every rank holds all discs, the face contacts are summed over the
//    ranks, and the discs' contacts with each other turn round-off into
//    slightly different contact histories, 3e-3 of the largest force
//    apart; the forces must agree within 1e-2 and the eroded volumes as
//    above (a face contact counted on two ranks, or a disc missing on
//    one, is of order one), with the inscribed discs
//    (Solver/Explicit/Particle area fraction = 0);
//  - the same cut with the shipped volume-keeping discs (area fraction
//    0.82): their denser contacts carry round-off further, and a serial
//    run whose cutter speed is changed by 1e-13 (relative) erodes the
//    cut's one or two cells at records more than one apart and parts
//    from the unchanged run by 3.5e-3 of the largest force, as the two
//    ranks do (2.7e-3, one cell more), measured on 2026-12-24; only the
//    forces (1e-2), the steps and the dofs are compared;
//  - the corner contact, whose springs act on the exposed faces of ghost
//    cells and whose state passes from rank to rank: a sharp cutter's
//    corner slid 2 mm, 15 um deep, over an elastic one-row sample (p4est
//    orders the coarse cells along x, so the 2 ranks split it near
//    x = 2 mm and the corner moves from rank 0's cells to rank 1's),
//    without damping: the forces agree within 1e-9 of the largest force.
//    (The eroding cut above with the corner contact parts at about 6e-3,
//    with its tension cracks a few records apart: its step is then below
//    the mass-scaling target and follows the deformation, so it carries
//    round-off further; that is the cut's sensitivity, not a partition
//    test.)
// The measured differences are printed on stderr.
#include "explicit_test_model.h"
#include "rockcut_mpi_comparison.h"

using namespace rockcut;

namespace
{
  /** The parameters of @p text without screen output. */
  RunParameters
  quiet(const std::string &text)
  {
    RunParameters p = read_run_parameters_from_string(text);
    p.output.screen = false;
    return p;
  }

  /**
   * A sharp cutter's corner slid 2 mm, 15 um deep, over an elastic
   * 4 x 0.25 mm sample, undamped, with the corner contact.
   */
  std::string
  sliding_corner()
  {
    return rockcut_tests::sharp_corner_on_elastic_block(R"(
subsection Rock sample
  set Height = 0.25 mm
end
subsection Cutter
  set Initial position = 1.0625 mm
  set Cut length       = 2 mm
end
subsection Loading
  set Cutter speed = 2 m/s
end
subsection Solver
  subsection Explicit
    set Local damping    = 0
    set Target time step = 0.02 us
    set Target time step factor = 0
    set Corner contact   = true
  end
end
)");
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log                       log;
  const std::string confined = "subsection Boundary conditions\n"
                               "  set Confining pressure = 10 MPa\n"
                               "end\n";
  rockcut_tests::compare_on_ranks(
    log,
    "indentation",
    quiet(rockcut_tests::explicit_indentation("0.05 mm", confined)),
    1e-9);
  rockcut_tests::compare_on_ranks(log,
                                  "indentation with local damping",
                                  quiet(rockcut_tests::explicit_indentation(
                                    "0.05 mm",
                                    confined + "subsection Solver\n"
                                               "  subsection Explicit\n"
                                               "    set Local damping = 0.8\n"
                                               "  end\n"
                                               "end\n")),
                                  1e-2);
  const std::string cut_law    = "subsection Material\n"
                                 "  subsection Softening\n"
                                 "    set Enable softening = false\n"
                                 "  end\n"
                                 "  subsection Damage\n"
                                 "    subsection Tension cut-off\n"
                                 "      set Regularisation length = 0.15 mm\n"
                                 "    end\n"
                                 "  end\n"
                                 "end\n";
  const auto        cut_solver = [](const bool         particles,
                             const std::string &area_fraction = "0") {
    return std::string("subsection Solver\n"
                              "  subsection Explicit\n"
                              "    set Local damping = 0\n"
                              "    set Corner contact = false\n"
                              "    set Crushed particles = ") +
           (particles ? "true" : "false") +
           "\n"
                  "    set Particle area fraction = " +
           area_fraction +
           "\n"
                  "  end\n"
                  "end\n";
  };
  rockcut_tests::compare_on_ranks(
    log,
    "eroding cut",
    quiet(rockcut_tests::explicit_cut("2 m/s", cut_law + cut_solver(false))),
    1e-3,
    1);
  rockcut_tests::compare_on_ranks(log,
                                  "eroding cut with crushed particles",
                                  quiet(rockcut_tests::explicit_cut(
                                    "2 m/s", cut_law + cut_solver(true, "0"))),
                                  1e-2,
                                  1);
  rockcut_tests::compare_on_ranks(
    log,
    "eroding cut with volume-keeping crushed particles",
    quiet(
      rockcut_tests::explicit_cut("2 m/s", cut_law + cut_solver(true, "0.82"))),
    1e-2,
    0,
    false);
  rockcut_tests::compare_on_ranks(log,
                                  "corner sliding across the partition",
                                  quiet(sliding_corner()),
                                  1e-9);
  return log.exit_code();
}
