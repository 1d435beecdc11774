// The face neighbours of a cell on a mesh with hanging nodes, and its
// boundary faces: the walks that erosion and venting share.
#ifndef rockcut_solver_face_neighbors_h
#define rockcut_solver_face_neighbors_h

#include <deal.II/base/types.h>

#include <set>

namespace rockcut
{
  namespace solver
  {
    /**
     * Call @p visit with every active cell that shares a face, or a part of
     * a face next to a refined neighbour, with @p cell (artificial cells
     * included: the caller filters them).
     */
    template <typename Iterator, typename Visitor>
    void
    for_each_face_neighbor(const Iterator &cell, const Visitor &visit)
    {
      for (const unsigned int f : cell->face_indices())
        if (!cell->at_boundary(f))
          {
            const auto face = cell->face(f);
            if (!face->has_children())
              visit(cell->neighbor(f));
            else
              for (unsigned int sf = 0; sf < face->n_children(); ++sf)
                visit(cell->neighbor_child_on_subface(f, sf));
          }
    }

    /** Whether @p cell has a face on one of the boundaries @p ids. */
    template <typename Iterator>
    bool
    touches_boundary(const Iterator                             &cell,
                     const std::set<dealii::types::boundary_id> &ids)
    {
      for (const unsigned int f : cell->face_indices())
        if (cell->at_boundary(f) && ids.count(cell->face(f)->boundary_id()))
          return true;
      return false;
    }
  } // namespace solver
} // namespace rockcut

#endif
