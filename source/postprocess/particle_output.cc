#include <deal.II/base/utilities.h>

#include <rockcut/postprocess/particle_output.h>

#include <fstream>
#include <iostream>

namespace rockcut
{
  namespace postprocess
  {
    namespace
    {
      /** Fields per particle: radius, 3 vectors, number. */
      template <int dim>
      constexpr unsigned int n_fields = 2 + 3 * dim;
    } // namespace

    template <int dim>
    ParticlePatches<dim>::ParticlePatches(
      const std::vector<ParticleRecord<dim>> &particles)
      : patches(particles.size())
    {
      for (unsigned int i = 0; i < particles.size(); ++i)
        {
          const ParticleRecord<dim>  &p     = particles[i];
          DataOutBase::Patch<0, dim> &patch = patches[i];
          patch.vertices[0]                 = p.position;
          patch.patch_index                 = i;
          patch.data.reinit(n_fields<dim>, 1);
          patch.data(0, 0) = p.radius;
          for (unsigned int d = 0; d < dim; ++d)
            {
              patch.data(1 + d, 0)           = p.velocity[d];
              patch.data(1 + dim + d, 0)     = p.relative_velocity[d];
              patch.data(1 + 2 * dim + d, 0) = p.force[d];
            }
          patch.data(1 + 3 * dim, 0) = p.id;
        }
    }

    template <int dim>
    const std::vector<DataOutBase::Patch<0, dim>> &
    ParticlePatches<dim>::get_patches() const
    {
      return patches;
    }

    template <int dim>
    std::vector<std::string>
    ParticlePatches<dim>::get_dataset_names() const
    {
      std::vector<std::string> names{"radius"};
      for (const char *vector : {"velocity", "relative_velocity", "force"})
        names.insert(names.end(), dim, vector);
      names.emplace_back("id");
      return names;
    }

    template <int dim>
    std::vector<
      std::tuple<unsigned int,
                 unsigned int,
                 std::string,
                 DataComponentInterpretation::DataComponentInterpretation>>
    ParticlePatches<dim>::get_nonscalar_data_ranges() const
    {
      std::vector<
        std::tuple<unsigned int,
                   unsigned int,
                   std::string,
                   DataComponentInterpretation::DataComponentInterpretation>>
                   ranges;
      unsigned int first = 1;
      for (const char *vector : {"velocity", "relative_velocity", "force"})
        {
          ranges.emplace_back(
            first,
            first + dim - 1,
            vector,
            DataComponentInterpretation::component_is_part_of_vector);
          first += dim;
        }
      return ranges;
    }

    template <int dim>
    ParticleOutput<dim>::ParticleOutput(const std::string &directory)
      : directory(directory)
    {}

    template <int dim>
    void
    ParticleOutput<dim>::write(
      const std::vector<ParticleRecord<dim>> &particles,
      const unsigned int                      record,
      const double                            time,
      const MPI_Comm                          comm)
    {
      if (Utilities::MPI::this_mpi_process(comm) != 0)
        return;
      const std::string name =
        "particles_" + Utilities::int_to_string(record, 5) + ".vtu";
      std::ofstream out(directory + name);
      // Only rank 0 writes: an exception here would leave the other ranks
      // waiting in their next collective call.
      if (!out)
        {
          std::cerr << "rockcut: cannot write " << directory << name
                    << "; the particles of this record are not written\n";
          return;
        }
      ParticlePatches<dim>(particles).write_vtu(out);
      pvd_records.emplace_back(time, name);
      std::ofstream pvd(directory + "particles.pvd");
      DataOutBase::write_pvd_record(pvd, pvd_records);
    }

    template class ParticlePatches<2>;
    template class ParticlePatches<3>;
    template class ParticleOutput<2>;
    template class ParticleOutput<3>;
  } // namespace postprocess
} // namespace rockcut
