// The crack band of the crushing (Material/Softening/Softening band
// width L): a cell of size h softens over the softening strain times L/h.
// Checks, against closed forms:
//  - the shipped law's strength past the table's end at a mean pressure p
//    is sigma_end + (sigma_r - sigma_end) s with s = dk/(De_0 (1 + p/p_d) f)
//    for the band factors f = 0.5, 1, 2 (1e-12), so that the plastic strain
//    to the residual, times h = L/f, is the same slip on every mesh;
//  - in the main job's mesh (prm/paper_fem_2d.prm) with L = 0.15 mm, every
//    point's factor is max(1, L/h) with h its cell's size, and the factors
//    are those of the refinement levels' sizes, 1.2 mm/2^k: 1 in the groove
//    band (level 3) and in the larger cells, 2 in the floor strip (level 4);
//  - without the entry every factor is 1 (the softening strain as given);
//  - the return mapping softens over the factor: along simple shear under
//    20.7 MPa (no pressure dependence of the ductility, p_d = 0) every
//    softening state has s = (kappa - kappa_end)/(De_0 f) (1e-9), for
//    f = 1 and 2;
//  - 'Distortion limit scaling = slip' removes a point of factor 2 at twice
//    the distortion limit (set to 0.5 here), 'strain' at the limit.
#include <deal.II/base/mpi.h>

#include <rockcut/geometry/obstacle_setup.h>
#include <rockcut/geometry/refinement_zones.h>
#include <rockcut/material/rock_material.h>
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/solver/erosion.h>
#include <rockcut/solver/fe_model.h>

#include <cmath>
#include <set>

#include "rockcut_tests.h"

#include "material_point_driver.h"

using namespace rockcut;
using namespace dealii;

namespace
{
  /** The main job's parameters with the entries @p extra appended. */
  RunParameters
  main_job(const std::string &extra)
  {
    return read_run_parameters_from_string(
      "include " SOURCE_DIR "/../prm/paper_fem_2d.prm\n" + extra);
  }

  /** The strength against its closed form for band factor @p f. */
  void
  check_strength(rockcut_tests::Log &log, const double f)
  {
    const material::MaterialParameters m   = main_job("").material;
    const material::StrengthModel strength = material::make_strength_model(m);
    const double                  p        = 20.7e6;
    const double                  span     = m.softening.softening_strain *
                        (1 + p / m.softening.ductility_pressure) * f;
    const double end   = strength.table_end();
    const double peak  = m.hardening.table.back().second;
    bool         match = true;
    for (const double share : {0.1, 0.5, 0.9, 1.5})
      {
        const double s        = std::min(1.0, share);
        const double expected = peak + (strength.residual_sigma_c() - peak) * s;
        const double value = strength.at(end + share * span, p, 0, f).sigma_c;
        match = match && std::abs(value - expected) <= 1e-12 * peak;
      }
    log.check("band factor " + rockcut_tests::rounded(f) +
                ": strength on the closed form of the softening",
              match);
  }

  /**
   * Whether every softening state of simple shear (eps_xy to 0.3) under
   * 20.7 MPa from a point of band factor @p f has s on its closed form.
   */
  bool
  shear_softens_over_factor(const double f)
  {
    const RunParameters p   = main_job(R"(
subsection Material
  subsection Softening
    set Ductility pressure = 0
  end
end
)");
    const auto          law = material::make_rock_law(p.material);
    const double end    = material::make_strength_model(p.material).table_end();
    const double stress = 20.7e6;
    material::MaterialPointState start;
    start.band_factor      = f;
    unsigned int softening = 0;
    bool         match     = true;
    for (const auto &point :
         rockcut_tests::simple_shear(law, start, stress, 0.3, 1500))
      {
        const auto  &state = point.response.state;
        const double s     = state.softening;
        if (s <= 0 || s >= 1)
          continue;
        ++softening;
        const double expected = (state.equivalent_plastic_strain - end) /
                                (p.material.softening.softening_strain * f);
        match = match && std::abs(s - expected) <= 1e-9;
      }
    return softening > 10 && match;
  }

  /**
   * The distortion limit of the checks (no unit): the main job sets none,
   * so they set 0.5, the lower end of the explicit codes' 0.5-2.
   */
  const double distortion_limit = 0.5;

  /** Which way a point of factor 2 at plastic strain @p kappa fails. */
  solver::FailureMode
  distortion(const double kappa, const std::string &scaling)
  {
    const RunParameters p = main_job(
      "subsection Erosion\n set Distortion limit = " +
      rockcut_tests::rounded(distortion_limit) +
      "\n set Distortion limit scaling = " + scaling + "\nend\n");
    material::MaterialPointState state;
    state.band_factor               = 2;
    state.equivalent_plastic_strain = kappa;
    return solver::point_failure(state, p.erosion, 0.99);
  }

  /** The factors of the main job's points, checked against L/h. */
  std::set<long>
  point_factors(rockcut_tests::Log &log, const std::string &extra)
  {
    const RunParameters p = main_job(extra);
    const auto obstacle   = geometry::make_obstacle<2>(p.obstacle, p.cutter);
    const auto path = geometry::make_obstacle_path<2>(p.obstacle, p.cutter);
    solver::FEModel<2> model(MPI_COMM_WORLD,
                             p,
                             geometry::make_refinement_zones(p.refinement,
                                                             path,
                                                             *obstacle),
                             0);
    const double       band = p.material.softening.band_width;
    std::set<long>     factors;
    bool               match = true;
    for (const auto &cell : model.triangulation->active_cell_iterators())
      if (cell->is_locally_owned())
        for (const auto &point : model.history(cell))
          {
            const double f = point->committed.band_factor;
            const double expected =
              band > 0 ? std::max(1.0, band / std::sqrt(cell->measure())) : 1.0;
            match = match && std::abs(f - expected) <= 1e-9 * expected &&
                    point->trial.band_factor == f;
            factors.insert(std::lround(8 * f));
          }
    log.check("every point's factor is max(1, L/h) (" +
                std::string(band > 0 ? "L = 0.15 mm" : "no band width") + ")",
              match);
    return factors;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log               log;
  for (const double f : {0.5, 1.0, 2.0})
    check_strength(log, f);

  // 8 f for the sizes 1.2 mm/2^k, k = 0..4: f = max(1, 0.125 2^k).
  const std::set<long> levels = {8, 16};
  const std::set<long> banded = point_factors(log, R"(
subsection Material
  subsection Softening
    set Softening band width = 0.15 mm
  end
end
)");
  bool                 inside = true;
  for (const long f : banded)
    inside = inside && levels.count(f) == 1;
  log.check("the factors are those of the refinement levels' sizes", inside);
  log.check("factor 1 in the groove band and 2 in the floor strip",
            banded.count(8) == 1 && banded.count(16) == 1);
  const std::set<long> plain = point_factors(log, "");
  log.check("without a band width every factor is 1",
            plain == std::set<long>{8});
  for (const double f : {1.0, 2.0})
    log.check("simple shear, band factor " + rockcut_tests::rounded(f) +
                ": s = (kappa - kappa_end)/(De_0 f)",
              shear_softens_over_factor(f));
  const double limit = distortion_limit;
  using solver::FailureMode;
  log.check("'strain': a point of factor 2 goes at the distortion limit",
            distortion(0.99 * limit, "strain") == FailureMode::none &&
              distortion(1.01 * limit, "strain") == FailureMode::distortion);
  log.check("'slip': a point of factor 2 goes at twice the limit",
            distortion(1.99 * limit, "slip") == FailureMode::none &&
              distortion(2.01 * limit, "slip") == FailureMode::distortion);
  return log.exit_code();
}
