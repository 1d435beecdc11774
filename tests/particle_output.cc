// The crushed particles' output (postprocess::ParticleOutput): three
// particles of known position, radius, velocity, relative velocity, force
// and number, and a record without particles. Checks:
//  - the patches written as legacy ASCII VTK (the same patches as the VTU
//    files) give back every particle's position and fields, the 2D
//    vectors padded with a zero third component (relative 1e-5, the
//    digits of the ASCII file; the padding exactly 0);
//  - each record's particles_NNNNN.vtu declares its number of points (3,
//    then 0) and the fields radius, velocity, relative_velocity, force and
//    id;
//  - particles.pvd lists both records with their load parameters;
//  - an explicit cut with crushed particles (prm/paper_fem_2d.prm shrunk,
//    one record in five written) writes as many particle records as
//    solution records, the last with as many points (some) as the screen's
//    last record has particles.
#include <rockcut/config.h>
#include <rockcut/postprocess/particle_output.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "rockcut_tests.h"

using namespace rockcut;
using namespace dealii;

namespace
{
  using Record = postprocess::ParticleRecord<2>;

  /** Three particles with distinct values in every field. */
  std::vector<Record>
  three_particles()
  {
    std::vector<Record> particles(3);
    for (unsigned int i = 0; i < 3; ++i)
      {
        Record &p           = particles[i];
        p.position          = Point<2>(1e-3 * (i + 1), -2e-4 * i);
        p.radius            = 1e-5 * (i + 2);
        p.velocity          = Tensor<1, 2>({0.5 + i, -0.25 * i});
        p.relative_velocity = p.velocity - Tensor<1, 2>({1.0, 0.0});
        p.force             = Tensor<1, 2>({10.0 * i, -3.0 - i});
        p.id                = 7 + 2 * i;
      }
    return particles;
  }

  /** The numbers after the line starting with @p header in @p text. */
  std::vector<double>
  numbers_after(const std::string &text,
                const std::string &header,
                const unsigned int count)
  {
    std::vector<double> values;
    const auto          at = text.find(header);
    if (at == std::string::npos)
      return values;
    std::istringstream in(text.substr(text.find('\n', at) + 1));
    double             x;
    while (values.size() < count && in >> x)
      values.push_back(x);
    return values;
  }

  /** The @p count values of the scalar field @p name in VTK @p text. */
  std::vector<double>
  scalar_field(const std::string &text,
               const std::string &name,
               const unsigned int count)
  {
    const auto at = text.find("SCALARS " + name + " ");
    if (at == std::string::npos)
      return {};
    return numbers_after(text.substr(at), "LOOKUP_TABLE", count);
  }

  /** Does @p values hold @p expected to the relative @p tolerance? */
  bool
  matches(const std::vector<double> &values,
          const std::vector<double> &expected,
          const double               tolerance)
  {
    if (values.size() != expected.size())
      return false;
    for (unsigned int i = 0; i < values.size(); ++i)
      if (std::abs(values[i] - expected[i]) > tolerance * std::abs(expected[i]))
        return false;
    return true;
  }

  /** The values of @p particles in the patches' ASCII VTK. */
  void
  check_fields(rockcut_tests::Log &log, const std::vector<Record> &particles)
  {
    std::ostringstream vtk;
    postprocess::ParticlePatches<2>(particles).write_vtk(vtk);
    const std::string   text = vtk.str();
    std::vector<double> points, radius, velocity, relative, force, id;
    for (const Record &p : particles)
      {
        points.insert(points.end(), {p.position[0], p.position[1], 0.0});
        radius.push_back(p.radius);
        velocity.insert(velocity.end(), {p.velocity[0], p.velocity[1], 0.0});
        relative.insert(relative.end(),
                        {p.relative_velocity[0], p.relative_velocity[1], 0.0});
        force.insert(force.end(), {p.force[0], p.force[1], 0.0});
        id.push_back(p.id);
      }
    log.check("positions",
              matches(numbers_after(text, "POINTS", 9), points, 1e-5));
    log.check("radius", matches(scalar_field(text, "radius", 3), radius, 1e-5));
    log.check("velocity",
              matches(numbers_after(text, "VECTORS velocity", 9),
                      velocity,
                      1e-5));
    log.check("relative velocity",
              matches(numbers_after(text, "VECTORS relative_velocity", 9),
                      relative,
                      1e-5));
    log.check("force",
              matches(numbers_after(text, "VECTORS force", 9), force, 1e-5));
    log.check("id", matches(scalar_field(text, "id", 3), id, 1e-5));
  }

  /** The count of @p word in @p text. */
  unsigned int
  count(const std::string &text, const std::string &word)
  {
    unsigned int n = 0;
    for (auto at = text.find(word); at != std::string::npos;
         at      = text.find(word, at + 1))
      ++n;
    return n;
  }

  /** The last match of @p pattern's first group in @p text, or -1. */
  int
  last_number(const std::string &text, const std::string &pattern)
  {
    int              last = -1;
    const std::regex re(pattern);
    for (auto it = std::sregex_iterator(text.begin(), text.end(), re);
         it != std::sregex_iterator();
         ++it)
      last = std::stoi((*it)[1].str());
    return last;
  }

  /**
   * The main job shrunk to groove level 1 and a 1.5 mm cut (a few hundred
   * records, crushed particles made by its erosion), one record in five
   * written: as many particle records as solution records, and the last
   * with the screen's particles, some.
   */
  void
  check_run(rockcut_tests::Log &log)
  {
    std::ofstream("run.prm")
      << "include " SOURCE_DIR "/../prm/paper_fem_2d.prm\n"
      << "subsection Mesh refinement\n set Groove refinement levels = 1\n"
      << "end\nsubsection Cutter\n set Cut length = 1.5 mm\nend\n"
      << "subsection Loading\n set Cut steps = 120\nend\n"
      << "subsection Output\n set Output directory = run\n"
      << " set Visualization interval = 5\nend\n";
    const std::string command =
      std::string(ROCKCUT_BINARY_DIR) + "/rockcut run.prm > run.log 2>&1";
    log.check("explicit run succeeds", std::system(command.c_str()) == 0);
    const std::string solution  = rockcut_tests::read_file("run/solution.pvd");
    const std::string particles = rockcut_tests::read_file("run/particles.pvd");
    const unsigned int n        = count(solution, "<DataSet");
    log.check("as many particle records as solution records (" +
                std::string(n > 0 ? "some" : "none") + ")",
              n > 0 && count(particles, "<DataSet") == n);
    const int record =
      last_number(particles, "file=\"particles_([0-9]+)\\.vtu\"");
    const std::string last = rockcut_tests::read_file(
      "run/particles_" + Utilities::int_to_string(record, 5) + ".vtu");
    const int points = last_number(last, "NumberOfPoints=\"([0-9]+)\"");
    log.check("the last record's points are the screen's particles, some",
              record >= 0 && points > 0 &&
                points == last_number(rockcut_tests::read_file("run.log"),
                                      "particles +([0-9]+)"));
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log               log;
  const std::vector<Record>        particles = three_particles();
  check_fields(log, particles);

  std::filesystem::create_directories("particles");
  postprocess::ParticleOutput<2> output("particles/");
  output.write(particles, 10, 0.5, MPI_COMM_WORLD);
  output.write({}, 20, 1.25, MPI_COMM_WORLD);
  const std::string first =
    rockcut_tests::read_file("particles/particles_00010.vtu");
  const std::string second =
    rockcut_tests::read_file("particles/particles_00020.vtu");
  log.check("record 10 has 3 points",
            first.find("NumberOfPoints=\"3\"") != std::string::npos);
  log.check("record 20 has 0 points",
            second.find("NumberOfPoints=\"0\"") != std::string::npos);
  for (const char *name :
       {"radius", "velocity", "relative_velocity", "force", "id"})
    log.check(std::string("record 10 has field ") + name,
              first.find(std::string("Name=\"") + name + "\"") !=
                std::string::npos);
  const std::string pvd = rockcut_tests::read_file("particles/particles.pvd");
  log.check("pvd lists both records",
            pvd.find("timestep=\"0.5\"") != std::string::npos &&
              pvd.find("particles_00010.vtu") != std::string::npos &&
              pvd.find("timestep=\"1.25\"") != std::string::npos &&
              pvd.find("particles_00020.vtu") != std::string::npos);
  check_run(log);
  return log.exit_code();
}
