// Sealed cracks stay ('Erosion/Sealed cracks stay', 2 ranks): an open crack
// (tensile damage at its cap with the major effective stress >= 0) removes
// its cell only where the mud reaches it, a face on a pressurised boundary
// or on a vented eroded cell. On an elastic block (4 x 4 mm, 0.25 mm
// cells) two sets of cells are cracked by hand:
//  - a column of four cells from the top face down: each erosion pass
//    opens one more cell to the mud, so after pass k the top k cells are
//    eroded (and vented), the whole column after four passes;
//  - a slit of four cells at 2 mm depth, away from every boundary: it
//    stays in every pass, a damaged cell that carries compression.
// With the rule off one pass removes all eight cells. The counts are sums
// over both ranks, so the flood of the vented flags across the partition
// is checked too.
#include <deal.II/base/mpi.h>

#include <rockcut/parameters/run_parameters.h>
#include <rockcut/solver/erosion.h>

#include "rockcut_tests.h"

#include "rockcut_test_model.h"

using namespace rockcut;
using namespace dealii;

namespace
{
  /** The block with the rule switched on or off. */
  std::string
  block(const bool sealed_cracks_stay)
  {
    return rockcut_tests::small_sample_2d() + rockcut_tests::elastic_rock() +
           rockcut_tests::damage_and_erosion() + R"(
subsection Rock sample
  set Height = 4 mm
end
subsection Mesh refinement
  set Groove refinement levels = 0
end
subsection Erosion
  set Erodible region = everywhere
  set Sealed cracks stay = )" +
           std::string(sealed_cracks_stay ? "true" : "false") + R"(
end
)";
  }

  /** Whether a cell centre lies in the column from the top face. */
  bool
  in_column(const Point<2> &c)
  {
    return std::abs(c[0] - 1.625e-3) < 1e-6 && c[1] > -1e-3;
  }

  /** Whether a cell centre lies in the slit at 2 mm depth. */
  bool
  in_slit(const Point<2> &c)
  {
    return std::abs(c[1] + 2.125e-3) < 1e-6 && c[0] > 2e-3 && c[0] < 3e-3;
  }

  /** Crack the owned cells of the column and the slit open. */
  void
  crack(solver::FEModel<2> &model, const double max_damage)
  {
    for (const auto &cell : model.triangulation->active_cell_iterators())
      if (cell->is_locally_owned() &&
          (in_column(cell->center()) || in_slit(cell->center())))
        for (auto &point : model.history(cell))
          {
            point->committed.damage.damage                 = max_damage;
            point->committed.damage.effective_major_stress = 1e6;
          }
  }

  /** Eroded cells of the column and of the slit, and vented ones. */
  std::array<unsigned int, 3>
  count(const solver::FEModel<2> &model)
  {
    std::array<unsigned int, 3> n = {{0, 0, 0}};
    for (const auto &cell : model.triangulation->active_cell_iterators())
      if (cell->is_locally_owned() && model.is_eroded(cell))
        {
          n[0] += in_column(cell->center());
          n[1] += in_slit(cell->center());
          n[2] += model.is_vented(cell);
        }
    for (auto &value : n)
      value = Utilities::MPI::sum(value, model.comm);
    return n;
  }

  /** The erosion of @p model with the parameters @p p, erodible anywhere. */
  solver::Erosion<2>
  make_erosion(const RunParameters &p, solver::FEModel<2> &model)
  {
    return solver::Erosion<2>(p.erosion,
                              model,
                              p.material.damage.max_damage,
                              geometry::boundary_id::bottom,
                              BoundingBox<2>(std::make_pair(Point<2>(-1, -1),
                                                            Point<2>(1, 1))));
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log               log;
  {
    const RunParameters p     = read_run_parameters_from_string(block(true));
    const auto          model = rockcut_tests::make_model_2d(p, MPI_COMM_WORLD);
    crack(*model, p.material.damage.max_damage);
    auto erosion  = make_erosion(p, *model);
    bool in_order = true, slit_stays = true;
    for (unsigned int pass = 1; pass <= 6; ++pass)
      {
        erosion.erode();
        const auto n = count(*model);
        in_order     = in_order && n[0] == std::min(pass, 4u) && n[2] == n[0];
        slit_stays   = slit_stays && n[1] == 0;
      }
    log.check("sealed cracks stay: the column opens one cell per pass from "
              "the top, each eroded cell vented",
              in_order);
    log.check("sealed cracks stay: the sealed slit is never removed",
              slit_stays);
  }
  {
    const RunParameters p     = read_run_parameters_from_string(block(false));
    const auto          model = rockcut_tests::make_model_2d(p, MPI_COMM_WORLD);
    crack(*model, p.material.damage.max_damage);
    auto erosion = make_erosion(p, *model);
    erosion.erode();
    const auto n = count(*model);
    log.check("without the rule one pass removes the column and the slit",
              n[0] == 4 && n[1] == 4);
  }
  return log.exit_code();
}
