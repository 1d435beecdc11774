// Chip hold-down: which eroded cells the mud reaches, so that the faces they
// expose carry the confining pressure.
#ifndef rockcut_solver_venting_h
#define rockcut_solver_venting_h

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/types.h>

#include <deal.II/grid/tria.h>

#include <set>
#include <vector>

namespace rockcut
{
  namespace solver
  {
    using namespace dealii;

    /**
     * The entry "Chip hold-down" of subsection "Erosion": whether a face
     * exposed by erosion carries the confining pressure only when the mud
     * can reach it (see find_vented_cells()), or at once.
     */
    struct HoldDownParameters
    {
      /** Whether sealed eroded cells keep the mud out. */
      bool enabled = true;

      /** Declare the entry in subsection "Erosion". */
      static void
      declare(ParameterHandler &prm);
      /** Read the entry from subsection "Erosion". */
      void
      parse(ParameterHandler &prm);
    };

    /**
     * The eroded cells that the mud reaches: an eroded cell with a face on
     * one of the boundaries @p open_boundaries (those that carry the
     * confining pressure) is vented, and so is every eroded cell that shares
     * a face, or a part of one next to a refined neighbour, with a vented
     * cell. The other eroded cells form sealed cavities and crack bands.
     *
     * @p eroded are the eroded-cell flags by active cell index, valid on
     * locally owned and ghost cells. On return @p vented holds the vented
     * flags, valid on locally owned and ghost cells. The flood fill runs
     * over the locally owned cells, the ghost layer carrying the front
     * between ranks, and repeats until no rank adds a cell, so the result
     * does not depend on the partition. @p triangulation must be a parallel
     * triangulation. Returns the number of rounds (at least 1).
     */
    template <int dim>
    unsigned int
    find_vented_cells(const Triangulation<dim>           &triangulation,
                      const std::vector<char>            &eroded,
                      const std::set<types::boundary_id> &open_boundaries,
                      std::vector<char>                  &vented);
  } // namespace solver
} // namespace rockcut

#endif
