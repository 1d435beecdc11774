// The rock sample: a block (or an imported Gmsh mesh) with named boundary
// ids and a priori refinement in the groove band and at the first contact.
#ifndef rockcut_geometry_rock_sample_h
#define rockcut_geometry_rock_sample_h

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <deal.II/distributed/tria_base.h>

#include <deal.II/grid/tria.h>

#include <memory>
#include <string>
#include <vector>

namespace rockcut
{
  namespace geometry
  {
    using namespace dealii;

    /**
     * Boundary ids of the rock sample. The block spans x in [0, length],
     * y in [-height, 0] and z in [-width/2, width/2]; y is vertical, the
     * original rock surface is y = 0 and the cut runs in the x-z plane.
     * Imported Gmsh meshes must tag their boundaries with these numbers
     * as physical groups.
     */
    namespace boundary_id
    {
      /** x = 0 */
      constexpr types::boundary_id left = 0;
      /** x = length */
      constexpr types::boundary_id right = 1;
      /** y = -height, the fixed base */
      constexpr types::boundary_id bottom = 2;
      /** y = 0, the surface the cutter works on */
      constexpr types::boundary_id top = 3;
      /** z = -width/2 (3D) */
      constexpr types::boundary_id front = 4;
      /** z = +width/2 (3D) */
      constexpr types::boundary_id back = 5;
    } // namespace boundary_id

    /** The name of a boundary id ("left", "top", ...). */
    std::string
    boundary_name(const types::boundary_id id);

    /** Boundary id for a name; throws InputError for unknown names. */
    types::boundary_id
    boundary_id_from_name(const std::string &name, const std::string &entry);

    /** How the sample mesh is made. */
    enum class MeshSource
    {
      block,
      gmsh
    };

    /** How the mesh is distributed over MPI ranks. */
    enum class Partitioner
    {
      p4est,
      metis
    };

    /** Parameters of subsection "Rock sample". Lengths in m. */
    struct RockSampleParameters
    {
      /** Sample length l along x. */
      double length = 14e-3;
      /** Sample height h along y. */
      double height = 4.8e-3;
      /** Sample width w along z (3D; the 2D forces are scaled by it). */
      double width = 12e-3;
      /** Target edge length of the coarse block cells. */
      double coarse_cell_size = 1.2e-3;
      /**
       * Depth below the surface of a coarse mesh line of the block (0: none,
       * uniform rows). With the depth of cut here the groove's floor lies on
       * a mesh line at every refinement level.
       */
      double mesh_line_depth = 0;
      /** Block or Gmsh file. */
      MeshSource source = MeshSource::block;
      /** Gmsh file (resolved path). */
      std::string mesh_file;
      /** p4est (default) or METIS through a fully distributed mesh. */
      Partitioner partitioner = Partitioner::p4est;

      /** Declare the entries of subsection "Rock sample". */
      static void
      declare(ParameterHandler &prm);
      /**
       * Read the entries of subsection "Rock sample". A relative mesh file
       * is looked up beside @p parameter_file first, then in the current
       * directory; a missing file is an InputError.
       */
      void
      parse(ParameterHandler &prm, const std::string &parameter_file);
    };

    /** Parameters of subsection "Mesh refinement". */
    struct MeshRefinementParameters
    {
      /** Uniform refinements of the coarse mesh. */
      unsigned int global_refinements = 0;
      /** Extra refinement levels in the groove band. */
      unsigned int groove_levels = 2;
      /** How far the band reaches below the depth of cut, in m. */
      double band_depth_margin = 0.5e-3;
      /** How far the band reaches beyond the cut path (x and z), in m. */
      double band_margin = 1e-3;
      /** Extra levels (beyond the band) around the first contact. */
      unsigned int contact_levels = 1;
      /** Radius of the first-contact refinement zone, in m. */
      double contact_radius = 1e-3;
      /** Extra levels (beyond the band) in the strip around the groove floor.
       */
      unsigned int floor_levels = 0;
      /** Half-thickness of the floor strip about the depth of cut, in m. */
      double floor_half_thickness = 0.1e-3;
      /**
       * Whether the groove band reaches back to the sample's face x = 0
       * (a pre-cut groove; set from 'Cutter/Pre-cut groove', not an entry).
       */
      bool band_from_front = false;
      /** Number of global refinement cycles of a run (convergence studies). */
      unsigned int n_cycles = 1;

      /** Declare the entries of subsection "Mesh refinement". */
      static void
      declare(ParameterHandler &prm);
      /** Read the entries of subsection "Mesh refinement". */
      void
      parse(ParameterHandler &prm);
    };

    /**
     * Target edge length of a cell in the groove band, in m: the coarse cell
     * size halved once per global and once per groove refinement level.
     */
    double
    groove_cell_size(const RockSampleParameters     &sample,
                     const MeshRefinementParameters &refinement);

    /** An axis-aligned region refined to a number of extra levels. */
    template <int dim>
    struct RefinementZone
    {
      /** The region. */
      BoundingBox<dim> box;
      /** How many times cells touching it are refined. */
      unsigned int levels;
    };

    /**
     * Fill @p triangulation with the coarse sample: a subdivided block with
     * colorized boundary ids, or the Gmsh file.
     */
    template <int dim>
    void
    make_coarse_sample(Triangulation<dim>         &triangulation,
                       const RockSampleParameters &parameters);

    /**
     * Refine @p triangulation globally, then refine every locally owned cell
     * that touches a zone, zone by zone, as often as the zone asks.
     */
    template <int dim>
    void
    refine_sample(Triangulation<dim>                     &triangulation,
                  const unsigned int                      global_refinements,
                  const std::vector<RefinementZone<dim>> &zones);

    /**
     * Build the distributed triangulation of the sample: p4est from the
     * coarse mesh, or a fully distributed one partitioned with METIS from a
     * refined serial mesh. The zones are applied in both cases.
     */
    template <int dim>
    std::unique_ptr<parallel::DistributedTriangulationBase<dim>>
    make_distributed_sample(const MPI_Comm              comm,
                            const RockSampleParameters &parameters,
                            const unsigned int          global_refinements,
                            const std::vector<RefinementZone<dim>> &zones);
  } // namespace geometry
} // namespace rockcut

#endif
