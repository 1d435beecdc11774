#include <deal.II/base/utilities.h>

#include <deal.II/distributed/fully_distributed_tria.h>
#include <deal.II/distributed/tria.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_in.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria_description.h>

#include <rockcut/geometry/rock_sample.h>
#include <rockcut/parameters/declare_entry.h>
#include <rockcut/parameters/input_error.h>
#include <rockcut/parameters/parameter_file.h>
#include <rockcut/parameters/units.h>

#include <cmath>
#include <fstream>

namespace rockcut
{
  namespace geometry
  {
    namespace
    {
      using units::Quantity;
      using units::QuantityPattern;

      const std::vector<std::string> &
      boundary_names()
      {
        static const std::vector<std::string> names = {
          "left", "right", "bottom", "top", "front", "back"};
        return names;
      }
    } // namespace

    std::string
    boundary_name(const types::boundary_id id)
    {
      return id < boundary_names().size() ? boundary_names()[id] :
                                            "id " + std::to_string(id);
    }

    types::boundary_id
    boundary_id_from_name(const std::string &name, const std::string &entry)
    {
      const auto &names = boundary_names();
      for (unsigned int i = 0; i < names.size(); ++i)
        if (names[i] == name)
          return i;
      throw InputError(entry + ": unknown boundary '" + name +
                       "'; allowed: left, right, bottom, top, front, back");
    }

    void
    RockSampleParameters::declare(ParameterHandler &prm)
    {
      prm.enter_subsection("Rock sample");
      declare_entry(prm,
                    "Length",
                    "14 mm",
                    QuantityPattern(Quantity::length, 0, 10, true),
                    "Sample length l along the cut (x). Unit: length (m, "
                    "mm, in; a bare number is m).");
      declare_entry(prm,
                    "Height",
                    "4.8 mm",
                    QuantityPattern(Quantity::length, 0, 10, true),
                    "Sample height h (y); the surface is y = 0 and the "
                    "fixed base y = -h. Unit: length.");
      declare_entry(prm,
                    "Width",
                    "12 mm",
                    QuantityPattern(Quantity::length, 0, 10, true),
                    "Sample width w (z in [-w/2, w/2]) in 3D. In 2D the "
                    "forces per unit width are multiplied by w. Unit: "
                    "length.");
      declare_entry(prm,
                    "Coarse cell size",
                    "1.2 mm",
                    QuantityPattern(Quantity::length, 0, 10, true),
                    "Target edge length of the coarse block cells before "
                    "refinement. Unit: length.");
      declare_entry(
        prm,
        "Mesh line depth",
        "0",
        QuantityPattern(Quantity::length, 0, 10),
        "Depth below the surface at which the block mesh has a coarse line "
        "of cells (0: uniform rows of about 'Coarse cell size'). Set it to "
        "the depth of cut to put the groove's floor on a mesh line at every "
        "refinement level: eroded cells then end at the floor instead of "
        "overcutting it by up to a cell. The rows above and below it are "
        "spaced as evenly as 'Coarse cell size' allows. Unit: length.");
      declare_entry(prm,
                    "Mesh source",
                    "block",
                    Patterns::Selection("block|gmsh"),
                    "'block' generates the l x h (x w) block; 'gmsh' reads "
                    "'Mesh file'.");
      declare_entry(
        prm,
        "Mesh file",
        "",
        Patterns::Anything(),
        "Gmsh .msh file (format 2 or 4) used with 'Mesh source = gmsh'. "
        "Boundaries carry physical tags 0 left (x = 0), 1 right, 2 bottom (y "
        "= -h, fixed), 3 top (y = 0), 4 front (z = -w/2), 5 back; the surface "
        "must be at y = 0. A relative path is looked up beside the parameter "
        "file, then beside the files it includes, then in the current "
        "directory.");
      declare_entry(prm,
                    "Partitioner",
                    "p4est",
                    Patterns::Selection("p4est|metis"),
                    "'p4est' distributes the mesh with "
                    "parallel::distributed::Triangulation; 'metis' "
                    "partitions the refined mesh with METIS into a "
                    "parallel::fullydistributed::Triangulation.");
      prm.leave_subsection();
    }

    void
    RockSampleParameters::parse(ParameterHandler  &prm,
                                const std::string &parameter_file)
    {
      prm.enter_subsection("Rock sample");
      const auto length_of = [&](const char *name) {
        return units::parse_quantity(prm.get(name), Quantity::length);
      };
      length           = length_of("Length");
      height           = length_of("Height");
      width            = length_of("Width");
      coarse_cell_size = length_of("Coarse cell size");
      mesh_line_depth  = length_of("Mesh line depth");
      source           = prm.get("Mesh source") == "block" ? MeshSource::block :
                                                             MeshSource::gmsh;
      mesh_file        = prm.get("Mesh file");
      partitioner = prm.get("Partitioner") == "p4est" ? Partitioner::p4est :
                                                        Partitioner::metis;
      prm.leave_subsection();

      require(mesh_line_depth < height,
              "Rock sample/Mesh line depth",
              "the mesh line must lie inside the sample: give a depth below "
              "the height " +
                units::format_quantity(height, Quantity::length) +
                " (0 for none)");
      if (source == MeshSource::gmsh)
        {
          require(!mesh_file.empty(),
                  "Rock sample/Mesh file",
                  "'Mesh source = gmsh' needs a mesh file; give its path");
          mesh_file =
            find_input_file(mesh_file, parameter_file, "Rock sample/Mesh file");
        }
    }

    void
    MeshRefinementParameters::declare(ParameterHandler &prm)
    {
      prm.enter_subsection("Mesh refinement");
      declare_entry(prm,
                    "Global refinements",
                    "0",
                    Patterns::Integer(0, 8),
                    "Uniform refinements of the coarse mesh. No unit.");
      declare_entry(prm,
                    "Groove refinement levels",
                    "2",
                    Patterns::Integer(0, 8),
                    "Extra refinement levels in the groove band: the "
                    "region the cutter sweeps, from the band depth margin "
                    "below the depth of cut up to the surface, along the "
                    "whole cut path. No unit.");
      declare_entry(prm,
                    "Band depth margin",
                    "0.5 mm",
                    QuantityPattern(Quantity::length, 0, 10),
                    "How far the groove band reaches below the depth of "
                    "cut. Unit: length.");
      declare_entry(prm,
                    "Band margin",
                    "1 mm",
                    QuantityPattern(Quantity::length, 0, 10),
                    "How far the groove band reaches beyond the cut path "
                    "ahead, behind and (3D) sideways of the groove. Unit: "
                    "length.");
      declare_entry(prm,
                    "Contact refinement levels",
                    "1",
                    Patterns::Integer(0, 8),
                    "Extra levels, beyond the groove band, in a box "
                    "around the point where the chamfer first touches the "
                    "rock. No unit.");
      declare_entry(prm,
                    "Contact refinement radius",
                    "1 mm",
                    QuantityPattern(Quantity::length, 0, 10),
                    "Half-size of the first-contact refinement box. Unit: "
                    "length.");
      declare_entry(prm,
                    "Floor refinement levels",
                    "0",
                    Patterns::Integer(0, 4),
                    "Extra levels, beyond the groove band, in a strip "
                    "along the whole band at the depth of cut (the groove's "
                    "floor). Whole cells are eroded, so the floor is cut "
                    "down to the next mesh line below the depth of cut; a "
                    "finer strip there removes less rock below the floor. "
                    "No unit.");
      declare_entry(prm,
                    "Floor band half-thickness",
                    "0.1 mm",
                    QuantityPattern(Quantity::length, 0, 10),
                    "The floor strip reaches this far above and below the "
                    "depth of cut. Unit: length.");
      declare_entry(prm,
                    "Number of cycles",
                    "1",
                    Patterns::Integer(1, 10),
                    "Number of runs of the whole load history, each on a "
                    "mesh refined once more globally (for convergence "
                    "studies and benchmarks); each cycle writes a row of "
                    "cycles.csv. No unit.");
      prm.leave_subsection();
    }

    void
    MeshRefinementParameters::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Mesh refinement");
      global_refinements = prm.get_integer("Global refinements");
      groove_levels      = prm.get_integer("Groove refinement levels");
      band_depth_margin =
        units::parse_quantity(prm.get("Band depth margin"), Quantity::length);
      band_margin =
        units::parse_quantity(prm.get("Band margin"), Quantity::length);
      contact_levels = prm.get_integer("Contact refinement levels");
      contact_radius =
        units::parse_quantity(prm.get("Contact refinement radius"),
                              Quantity::length);
      floor_levels = prm.get_integer("Floor refinement levels");
      floor_half_thickness =
        units::parse_quantity(prm.get("Floor band half-thickness"),
                              Quantity::length);
      n_cycles = prm.get_integer("Number of cycles");
      prm.leave_subsection();
    }

    namespace
    {
      /** Even steps of about @p size that fill @p extent. */
      std::vector<double>
      even_steps(const double extent, const double size)
      {
        const unsigned int n =
          std::max(1u, static_cast<unsigned int>(std::round(extent / size)));
        return std::vector<double>(n, extent / n);
      }

      /**
       * Rows from the base (y = -h) up to the surface of about @p size each,
       * with a row boundary at the height @p line above the base.
       */
      std::vector<double>
      rows_with_line(const double height, const double line, const double size)
      {
        std::vector<double> rows = even_steps(line, size);
        for (const double step : even_steps(height - line, size))
          rows.push_back(step);
        return rows;
      }
    } // namespace

    double
    groove_cell_size(const RockSampleParameters     &sample,
                     const MeshRefinementParameters &refinement)
    {
      return sample.coarse_cell_size /
             std::pow(2.0,
                      refinement.global_refinements + refinement.groove_levels);
    }

    template <int dim>
    void
    make_coarse_sample(Triangulation<dim>         &triangulation,
                       const RockSampleParameters &p)
    {
      if (p.source == MeshSource::gmsh)
        {
          GridIn<dim> grid_in;
          grid_in.attach_triangulation(triangulation);
          std::ifstream input(p.mesh_file);
          try
            {
              grid_in.read_msh(input);
            }
          catch (const ExceptionBase &e)
            {
              throw InputError("Rock sample/Mesh file: '" + p.mesh_file +
                               "' is not a readable " + std::to_string(dim) +
                               "D Gmsh mesh (" + e.get_exc_name() + ")");
            }
          return;
        }
      Point<dim>   lower, upper;
      const double extent[3] = {p.length, p.height, p.width};
      lower[1]               = -p.height;
      upper[0]               = p.length;
      if (dim == 3)
        {
          lower[2] = -p.width / 2;
          upper[2] = p.width / 2;
        }
      if (p.mesh_line_depth == 0)
        {
          // Uniform rows: the vertices exactly as before 'Mesh line depth'
          // (an eroding cut follows round-off differences of them).
          std::vector<unsigned int> repetitions(dim);
          for (unsigned int d = 0; d < dim; ++d)
            repetitions[d] = even_steps(extent[d], p.coarse_cell_size).size();
          GridGenerator::subdivided_hyper_rectangle(
            triangulation, repetitions, lower, upper, true);
          return;
        }
      std::vector<std::vector<double>> step_sizes(dim);
      for (unsigned int d = 0; d < dim; ++d)
        step_sizes[d] = d == 1 ? rows_with_line(p.height,
                                                p.height - p.mesh_line_depth,
                                                p.coarse_cell_size) :
                                 even_steps(extent[d], p.coarse_cell_size);
      GridGenerator::subdivided_hyper_rectangle(
        triangulation, step_sizes, lower, upper, true);
    }

    namespace
    {
      template <int dim>
      bool
      touches(const BoundingBox<dim> &cell_box, const BoundingBox<dim> &zone)
      {
        const auto   c         = cell_box.get_boundary_points();
        const auto   z         = zone.get_boundary_points();
        const double tolerance = 1e-12 * c.first.distance(c.second);
        for (unsigned int d = 0; d < dim; ++d)
          if (c.second[d] < z.first[d] + tolerance ||
              c.first[d] > z.second[d] - tolerance)
            return false;
        return true;
      }
    } // namespace

    template <int dim>
    void
    refine_sample(Triangulation<dim>                     &triangulation,
                  const unsigned int                      global_refinements,
                  const std::vector<RefinementZone<dim>> &zones)
    {
      triangulation.refine_global(global_refinements);
      unsigned int max_levels = 0;
      for (const auto &zone : zones)
        max_levels = std::max(max_levels, zone.levels);
      for (unsigned int pass = 0; pass < max_levels; ++pass)
        {
          for (const auto &cell : triangulation.active_cell_iterators())
            if (cell->is_locally_owned())
              for (const auto &zone : zones)
                if (pass < zone.levels &&
                    touches(cell->bounding_box(), zone.box))
                  {
                    cell->set_refine_flag();
                    break;
                  }
          triangulation.execute_coarsening_and_refinement();
        }
    }

    template <int dim>
    std::unique_ptr<parallel::DistributedTriangulationBase<dim>>
    make_distributed_sample(const MPI_Comm              comm,
                            const RockSampleParameters &p,
                            const unsigned int          global_refinements,
                            const std::vector<RefinementZone<dim>> &zones)
    {
      if (p.partitioner == Partitioner::p4est)
        {
          auto triangulation =
            std::make_unique<parallel::distributed::Triangulation<dim>>(
              comm, Triangulation<dim>::limit_level_difference_at_vertices);
          make_coarse_sample(*triangulation, p);
          refine_sample(*triangulation, global_refinements, zones);
          return triangulation;
        }

      // Every rank builds the refined serial mesh, METIS partitions it, and
      // each rank keeps its part in a fully distributed triangulation.
      Triangulation<dim> serial(
        Triangulation<dim>::limit_level_difference_at_vertices);
      make_coarse_sample(serial, p);
      refine_sample(serial, global_refinements, zones);
      GridTools::partition_triangulation(Utilities::MPI::n_mpi_processes(comm),
                                         serial,
                                         SparsityTools::Partitioner::metis);
      auto triangulation =
        std::make_unique<parallel::fullydistributed::Triangulation<dim>>(comm);
      triangulation->create_triangulation(
        TriangulationDescription::Utilities::
          create_description_from_triangulation(serial, comm));
      return triangulation;
    }

    template void
    make_coarse_sample<2>(Triangulation<2> &, const RockSampleParameters &);
    template void
    make_coarse_sample<3>(Triangulation<3> &, const RockSampleParameters &);
    template void
    refine_sample<2>(Triangulation<2> &,
                     const unsigned int,
                     const std::vector<RefinementZone<2>> &);
    template void
    refine_sample<3>(Triangulation<3> &,
                     const unsigned int,
                     const std::vector<RefinementZone<3>> &);
    template std::unique_ptr<parallel::DistributedTriangulationBase<2>>
    make_distributed_sample<2>(const MPI_Comm,
                               const RockSampleParameters &,
                               const unsigned int,
                               const std::vector<RefinementZone<2>> &);
    template std::unique_ptr<parallel::DistributedTriangulationBase<3>>
    make_distributed_sample<3>(const MPI_Comm,
                               const RockSampleParameters &,
                               const unsigned int,
                               const std::vector<RefinementZone<3>> &);
  } // namespace geometry
} // namespace rockcut
