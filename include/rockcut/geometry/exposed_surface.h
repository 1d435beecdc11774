// The rock's current free surface: the original free boundary plus the
// faces that erosion has exposed.
#ifndef rockcut_geometry_exposed_surface_h
#define rockcut_geometry_exposed_surface_h

#include <deal.II/base/types.h>

#include <deal.II/grid/tria.h>

#include <set>
#include <vector>

namespace rockcut
{
  namespace geometry
  {
    using namespace dealii;

    /**
     * Which faces of the rock mesh form its free surface. A face of a
     * surviving cell is on the surface when it lies on the original
     * boundary with one of the given boundary ids, or when the cell across
     * it has been eroded. A face whose neighbour is refined is exposed
     * subface by subface. Cells are flagged as eroded by their active cell
     * index; the flags must be known on locally owned and ghost cells.
     * With vented flags as well (the chip hold-down), a face across an
     * eroded cell counts only when that cell is vented: the confining
     * pressure's surface leaves out the faces of sealed cavities, the
     * contact surface (without vented flags) keeps them.
     */
    template <int dim>
    class ExposedSurface
    {
    public:
      /** The value that stands for "the whole face" in exposed_parts(). */
      static constexpr unsigned int whole_face = numbers::invalid_unsigned_int;

      /** A surface made of the boundary faces with ids @p boundaries. */
      explicit ExposedSurface(const std::set<types::boundary_id> &boundaries);

      /**
       * Use the eroded-cell flags @p flags (indexed by active cell index;
       * nullptr for no erosion). The vector must outlive this object.
       */
      void
      set_eroded_flags(const std::vector<char> *flags);

      /**
       * Use the vented flags @p flags (indexed by active cell index, known
       * on locally owned and ghost cells; nullptr: every eroded cell
       * counts). The vector must outlive this object.
       */
      void
      set_vented_flags(const std::vector<char> *flags);

      /** Whether @p cell has been eroded. */
      template <typename CellIterator>
      bool
      is_eroded(const CellIterator &cell) const
      {
        return eroded != nullptr && !cell->is_artificial() &&
               (*eroded)[cell->active_cell_index()] != 0;
      }

      /**
       * Whether the faces @p cell exposes are on the surface: it is eroded
       * and, with vented flags, vented.
       */
      template <typename CellIterator>
      bool
      is_open(const CellIterator &cell) const
      {
        return is_eroded(cell) &&
               (vented == nullptr || (*vented)[cell->active_cell_index()] != 0);
      }

      /**
       * The parts of face @p face_no of @p cell that are on the surface:
       * empty, {whole_face}, or the numbers of the exposed subfaces.
       */
      template <typename CellIterator>
      std::vector<unsigned int>
      exposed_parts(const CellIterator &cell, const unsigned int face_no) const;

      /** The original boundary ids of the surface. */
      const std::set<types::boundary_id> &
      boundary_ids() const
      {
        return boundaries;
      }

    private:
      std::set<types::boundary_id> boundaries;
      const std::vector<char>     *eroded = nullptr;
      const std::vector<char>     *vented = nullptr;
    };

    template <int dim>
    template <typename CellIterator>
    std::vector<unsigned int>
    ExposedSurface<dim>::exposed_parts(const CellIterator &cell,
                                       const unsigned int  face_no) const
    {
      if (is_eroded(cell))
        return {};
      const auto face = cell->face(face_no);
      if (face->at_boundary())
        {
          if (boundaries.count(face->boundary_id()))
            return {whole_face};
          return {};
        }
      if (eroded == nullptr)
        return {};
      if (face->has_children())
        {
          std::vector<unsigned int> parts;
          for (unsigned int sf = 0; sf < face->n_children(); ++sf)
            if (is_open(cell->neighbor_child_on_subface(face_no, sf)))
              parts.push_back(sf);
          return parts;
        }
      if (is_open(cell->neighbor(face_no)))
        return {whole_face};
      return {};
    }
  } // namespace geometry
} // namespace rockcut

#endif
