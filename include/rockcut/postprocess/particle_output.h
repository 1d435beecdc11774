// Graphical output of point particles (the explicit engine's crushed
// discs): one VTU file of vertices per record and a .pvd time index.
#ifndef rockcut_postprocess_particle_output_h
#define rockcut_postprocess_particle_output_h

#include <deal.II/base/data_out_base.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace rockcut
{
  namespace postprocess
  {
    using namespace dealii;

    /** One particle as the output writes it (SI units). */
    template <int dim>
    struct ParticleRecord
    {
      /** Position, m. */
      Point<dim> position;
      /** Radius, m. */
      double radius = 0;
      /** Velocity, m/s. */
      Tensor<1, dim> velocity;
      /** Velocity relative to the cutter, m/s. */
      Tensor<1, dim> relative_velocity;
      /** The contact force on it (N/m in 2D). */
      Tensor<1, dim> force;
      /** Its number, in the order of creation. */
      unsigned int id = 0;
    };

    /**
     * The particles of one record as deal.II patches of dimension 0 (as
     * Particles::DataOut writes a ParticleHandler): each particle is a
     * vertex with its radius, velocity, velocity relative to the cutter,
     * contact force and number. Vectors are written as vectors (glyphs in
     * ParaView).
     */
    template <int dim>
    class ParticlePatches : public DataOutInterface<0, dim>
    {
    public:
      /** The patches of @p particles. */
      explicit ParticlePatches(
        const std::vector<ParticleRecord<dim>> &particles);

    private:
      /** The particles' patches. */
      const std::vector<DataOutBase::Patch<0, dim>> &
      get_patches() const override;

      /** radius, velocity (dim), relative_velocity (dim), force (dim), id. */
      std::vector<std::string>
      get_dataset_names() const override;

      /** The three vectors' components. */
      std::vector<
        std::tuple<unsigned int,
                   unsigned int,
                   std::string,
                   DataComponentInterpretation::DataComponentInterpretation>>
      get_nonscalar_data_ranges() const override;

      /** One vertex patch per particle. */
      std::vector<DataOutBase::Patch<0, dim>> patches;
    };

    /**
     * Writes particles_NNNNN.vtu (NNNNN the record) and keeps
     * particles.pvd up to date, beside the mesh's solution files (VTU
     * whatever their format). The particles are the same on every rank:
     * rank 0 writes them, and a file it cannot open is reported on
     * std::cerr and skipped rather than thrown on one rank.
     */
    template <int dim>
    class ParticleOutput
    {
    public:
      /** Write into @p directory (ending in '/'). */
      explicit ParticleOutput(const std::string &directory);

      /** Write @p particles as record @p record at load parameter @p time. */
      void
      write(const std::vector<ParticleRecord<dim>> &particles,
            const unsigned int                      record,
            const double                            time,
            const MPI_Comm                          comm);

    private:
      /** Where the files go, ending in '/'. */
      std::string directory;
      /** The records written so far: load parameter and file name. */
      std::vector<std::pair<double, std::string>> pvd_records;
    };
  } // namespace postprocess
} // namespace rockcut

#endif
