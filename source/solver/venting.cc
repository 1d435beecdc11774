#include <deal.II/base/mpi.h>

#include <deal.II/grid/grid_tools.h>

#include <rockcut/parameters/declare_entry.h>
#include <rockcut/solver/face_neighbors.h>
#include <rockcut/solver/venting.h>

namespace rockcut
{
  namespace solver
  {
    void
    HoldDownParameters::declare(ParameterHandler &prm)
    {
      prm.enter_subsection("Erosion");
      declare_entry(
        prm,
        "Chip hold-down",
        "true",
        Patterns::Bool(),
        "Whether a face exposed by erosion carries the confining pressure "
        "only when the mud reaches it: when the eroded cell across it is "
        "connected, through eroded cells sharing faces, to an eroded cell "
        "with a face on a pressure boundary (open to the mud). Sealed "
        "cavities and eroded crack bands inside the rock then carry no "
        "pressure (a low-permeability rock keeps the mud out of new cracks, "
        "which holds a forming chip down). false: every exposed face carries "
        "the pressure at once (the drained limit). The contact candidates "
        "are every exposed face either way. See doc/erosion.md. No unit.");
      prm.leave_subsection();
    }

    void
    HoldDownParameters::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Erosion");
      enabled = prm.get_bool("Chip hold-down");
      prm.leave_subsection();
    }

    namespace
    {
      /**
       * Spread the vented flags from every known vented cell to the locally
       * owned eroded cells it reaches through faces; returns how many cells
       * this added.
       */
      template <int dim>
      unsigned int
      spread_locally(const Triangulation<dim> &triangulation,
                     const std::vector<char>  &eroded,
                     std::vector<char>        &vented)
      {
        using Iterator = typename Triangulation<dim>::active_cell_iterator;
        std::vector<Iterator> stack;
        for (const auto &cell : triangulation.active_cell_iterators())
          if (!cell->is_artificial() && vented[cell->active_cell_index()])
            stack.push_back(cell);
        unsigned int added = 0;
        while (!stack.empty())
          {
            const Iterator cell = stack.back();
            stack.pop_back();
            for_each_face_neighbor(cell, [&](const Iterator &neighbor) {
              const unsigned int index = neighbor->active_cell_index();
              if (neighbor->is_locally_owned() && eroded[index] &&
                  !vented[index])
                {
                  vented[index] = 1;
                  stack.push_back(neighbor);
                  ++added;
                }
            });
          }
        return added;
      }
    } // namespace

    template <int dim>
    unsigned int
    find_vented_cells(const Triangulation<dim>           &triangulation,
                      const std::vector<char>            &eroded,
                      const std::set<types::boundary_id> &open_boundaries,
                      std::vector<char>                  &vented)
    {
      using Iterator = typename Triangulation<dim>::active_cell_iterator;
      vented.assign(triangulation.n_active_cells(), 0);
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->is_locally_owned() && eroded[cell->active_cell_index()] &&
            touches_boundary(cell, open_boundaries))
          vented[cell->active_cell_index()] = 1;

      // Venting only grows, so the ghost copies need only hear of the
      // owned cells that are vented.
      const auto send = [&vented](const Iterator &cell) {
        return vented[cell->active_cell_index()] ?
                 std_cxx17::optional<char>(1) :
                 std_cxx17::optional<char>();
      };
      const auto receive = [&vented](const Iterator &cell, const char &) {
        vented[cell->active_cell_index()] = 1;
      };
      const MPI_Comm comm   = triangulation.get_communicator();
      unsigned int   rounds = 0, added = 0;
      // The ghost layer is brought up to date before each spread, so after
      // a round that added nothing anywhere it is up to date on return.
      do
        {
          ++rounds;
          GridTools::exchange_cell_data_to_ghosts<char, Triangulation<dim>>(
            triangulation, send, receive);
          added = spread_locally(triangulation, eroded, vented);
        }
      while (Utilities::MPI::max(added, comm) > 0);
      return rounds;
    }

    template unsigned int
    find_vented_cells<2>(const Triangulation<2> &,
                         const std::vector<char> &,
                         const std::set<types::boundary_id> &,
                         std::vector<char> &);
    template unsigned int
    find_vented_cells<3>(const Triangulation<3> &,
                         const std::vector<char> &,
                         const std::set<types::boundary_id> &,
                         std::vector<char> &);
  } // namespace solver
} // namespace rockcut
