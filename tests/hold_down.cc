// Chip hold-down ('Erosion/Chip hold-down', 2 ranks): a face exposed by
// erosion carries the confining pressure p only when the eroded cells behind
// it connect, through eroded cells sharing faces, to a pressure boundary.
// Elastic blocks with the geostatic initial stress -p I, cells eroded by
// hand (damaged to D_max, then Erosion::erode()):
//  (a) a sealed slit of half-length a, one cell thick: no pressure load on
//      its face nodes (without the hold-down each carries p h, the closed
//      form), Newton reaches equilibrium, and the slit closes; in 2D by the
//      plane-strain closure 4 p a (1 - nu^2)/E of a slit in an infinite
//      plane (within 10 %: the slit is a/16 thick, which adds about b/2a =
//      3 % to the opening of a thin elliptic hole of semi-axes a, b; the
//      nearest boundary is 4 a away; 16 Q1 cells per slit length), in 3D
//      (a square slit) by some amount;
//  (b) the same slit connected to the top face by an eroded channel: every
//      eroded cell is vented, the slit's face nodes carry p h (p h^2 in
//      3D), and the uniform state -p I stays in equilibrium: the free
//      residual and Newton's displacement vanish to round-off;
//  (c) on a mesh with hanging nodes, a hooked channel that enters from the
//      top among coarse cells and turns into the refined band (the flood
//      fill passes from coarse cells to their refined neighbours) is vented;
//      a coarse pocket, a fine pocket and a cell that touches the channel
//      only at a corner stay sealed: the flags are these, the same as on one
//      rank, and the geostatic state is in equilibrium except at the nodes
//      of the sealed cells.
#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <rockcut/material/rock_material.h>
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/solver/erosion.h>
#include <rockcut/solver/mechanics_assembler.h>
#include <rockcut/solver/newton_solver.h>

#include <algorithm>
#include <array>
#include <functional>
#include <limits>

#include "rockcut_tests.h"

#include "rockcut_test_model.h"

using namespace rockcut;
using namespace dealii;

namespace
{
  const double p_confining = 20e6;
  const double youngs      = 50e9;
  const double poisson     = 0.25;

  /** The elastic rock with damage, erosion anywhere and a tight Newton. */
  std::string
  material_parameters()
  {
    return rockcut_tests::elastic_rock() + rockcut_tests::damage_and_erosion() +
           R"(
subsection Boundary conditions
  set Confining pressure = 20 MPa
end
subsection Erosion
  set Erodible region = everywhere
  set Sealed cracks stay = false
end
subsection Solver
  set Linear solver = direct
  set Relative tolerance = 1e-12
end
)";
  }

  /**
   * A uniform block of @p length_mm x @p height_mm (x @p width_mm) with
   * cells of @p cell_mm: the small sample's cut, no refinement.
   */
  std::string
  block_parameters(const unsigned int dim,
                   const double       length_mm,
                   const double       height_mm,
                   const double       width_mm,
                   const double       cell_mm)
  {
    const auto mm = [](const double value) {
      return std::to_string(value) + " mm\n";
    };
    return rockcut_tests::small_sample_2d() +
           "set Dimension = " + std::to_string(dim) +
           "\nsubsection Rock sample\n  set Length = " + mm(length_mm) +
           "  set Height = " + mm(height_mm) + "  set Width = " + mm(width_mm) +
           "  set Coarse cell size = " + mm(cell_mm) +
           "end\nsubsection Mesh refinement\n  set Groove refinement levels = "
           "0\nend\n" +
           material_parameters();
  }

  template <int dim>
  using Region = std::function<bool(const Point<dim> &)>;

  /** Damage the owned cells whose centre is in @p region to D_max, erode. */
  template <int dim>
  solver::ErosionReport
  erode(solver::FEModel<dim> &model,
        const RunParameters  &p,
        const Region<dim>    &region)
  {
    for (const auto &cell : model.triangulation->active_cell_iterators())
      if (cell->is_locally_owned() && region(cell->center()))
        for (auto &point : model.history(cell))
          point->committed.damage.damage = p.material.damage.max_damage;
    Point<dim> far;
    for (unsigned int d = 0; d < dim; ++d)
      far[d] = 1;
    solver::Erosion<dim> erosion(p.erosion,
                                 model,
                                 p.material.damage.max_damage,
                                 geometry::boundary_id::bottom,
                                 BoundingBox<dim>(std::make_pair(-far, far)));
    return erosion.erode();
  }

  /** Counts of the eroded and vented cells (all ranks). */
  template <int dim>
  std::array<unsigned int, 2>
  count_flags(const solver::FEModel<dim> &model)
  {
    std::array<unsigned int, 2> n = {{0, 0}};
    for (const auto &cell : model.triangulation->active_cell_iterators())
      if (cell->is_locally_owned())
        {
          n[0] += model.is_eroded(cell);
          n[1] += model.is_vented(cell);
        }
    return {{Utilities::MPI::sum(n[0], model.comm),
             Utilities::MPI::sum(n[1], model.comm)}};
  }

  /**
   * Smallest and largest norm of the nodal vectors of @p v (ghosted) at
   * the vertices of owned cells in @p at (all ranks).
   */
  template <int dim>
  std::pair<double, double>
  nodal_norm_range(const solver::FEModel<dim>          &model,
                   const TrilinosWrappers::MPI::Vector &v,
                   const Region<dim>                   &at)
  {
    double low = std::numeric_limits<double>::max(), high = 0;
    for (const auto &cell : model.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int k : cell->vertex_indices())
          if (at(cell->vertex(k)))
            {
              Tensor<1, dim> value;
              for (unsigned int d = 0; d < dim; ++d)
                value[d] = v(cell->vertex_dof_index(k, d));
              low  = std::min(low, value.norm());
              high = std::max(high, value.norm());
            }
    return {Utilities::MPI::min(low, model.comm),
            Utilities::MPI::max(high, model.comm)};
  }

  /** Component @p d of @p u (ghosted) at the vertex @p x. */
  template <int dim>
  double
  vertex_value(const solver::FEModel<dim>          &model,
               const TrilinosWrappers::MPI::Vector &u,
               const Point<dim>                    &x,
               const unsigned int                   d)
  {
    double value = -std::numeric_limits<double>::max();
    for (const auto &cell : model.dof_handler.active_cell_iterators())
      if (cell->is_locally_owned())
        for (const unsigned int k : cell->vertex_indices())
          if (cell->vertex(k).distance(x) < 1e-9)
            value = u(cell->vertex_dof_index(k, d));
    return Utilities::MPI::max(value, model.comm);
  }

  /** Norm of the residual at @p u condensed with the supports. */
  template <int dim>
  double
  free_residual(solver::FEModel<dim>                &model,
                solver::MechanicsAssembler<dim>     &assembler,
                const TrilinosWrappers::MPI::Vector &u,
                TrilinosWrappers::MPI::Vector       &condensed)
  {
    TrilinosWrappers::MPI::Vector residual(model.owned, model.comm);
    assembler.assemble_residual(u, 1.0, residual);
    assembler.condense_residual(model.supports, condensed);
    model.reset_trial_history();
    return condensed.l2_norm();
  }

  /**
   * Newton's solve of the model without contact, from zero, into @p solution
   * (owned) and @p u (ghosted).
   */
  template <int dim>
  solver::NewtonReport
  solve(solver::FEModel<dim>            &model,
        const RunParameters             &p,
        solver::MechanicsAssembler<dim> &assembler,
        TrilinosWrappers::MPI::Vector   &solution,
        TrilinosWrappers::MPI::Vector   &u)
  {
    solver::LinearSolver      linear(p.solver,
                                solver::rigid_body_modes(model.mapping,
                                                         model.dof_handler,
                                                         model.owned,
                                                         model.comm));
    ConditionalOStream        quiet(std::cout, false);
    TimerOutput               timer(model.comm,
                      quiet,
                      TimerOutput::never,
                      TimerOutput::wall_times);
    solver::NewtonSolver<dim> newton(
      model, assembler, linear, p.solver, p.contact, timer);
    const auto obstacle = geometry::make_obstacle<dim>(p.obstacle, p.cutter);
    obstacle->set_translation(
      geometry::make_obstacle_path<dim>(p.obstacle, p.cutter).translation(0));
    solver::ContactState<dim> contact{{},
                                      {},
                                      contact::ContactActiveSet<dim>(0, 0),
                                      p.obstacle.direction};
    solution.reinit(model.owned, model.comm);
    TrilinosWrappers::MPI::Vector residual(model.owned,
                                           model.relevant,
                                           model.comm);
    const solver::NewtonReport    report =
      newton.solve(solution, *obstacle, 1.0, contact, residual);
    model.commit_history();
    u = solution;
    return report;
  }

  /** A slit and, if @p vented, a channel from its end to the top face. */
  template <int dim>
  struct Slit
  {
    /** Centre of the slit's upper face, m. */
    Point<dim> centre;
    /** Half-length (2D) or half-side (3D) a, and the cell size h, m. */
    double a, h;
    bool   vented;

    bool
    in_slit(const Point<dim> &c) const
    {
      bool inside = c[1] < centre[1] && c[1] > centre[1] - h;
      for (unsigned int d = 0; d < dim; ++d)
        if (d != 1)
          inside = inside && std::abs(c[d] - centre[d]) < a;
      return inside;
    }

    bool
    in_channel(const Point<dim> &c) const
    {
      bool inside = vented && c[1] > centre[1];
      for (unsigned int d = 0; d < dim; ++d)
        if (d != 1)
          inside = inside && c[d] > centre[d] + a - h && c[d] < centre[d] + a;
      return inside;
    }

    /** Nodes of the slit's faces at least 2 h from its rim. */
    bool
    on_faces(const Point<dim> &x) const
    {
      bool at = std::abs(x[1] - centre[1]) < 1e-9 ||
                std::abs(x[1] - centre[1] + h) < 1e-9;
      for (unsigned int d = 0; d < dim; ++d)
        if (d != 1)
          at = at && std::abs(x[d] - centre[d]) < a - 1.5 * h;
      return at;
    }
  };

  /**
   * Cases (a) and (b) on the block of @p text: the slit @p slit, sealed or
   * vented; returns the opening change of the slit at its centre, m.
   */
  template <int dim>
  double
  slit_case(rockcut_tests::Log &log,
            const std::string  &text,
            const Slit<dim>    &slit,
            const std::string  &tag)
  {
    const MPI_Comm      comm  = MPI_COMM_WORLD;
    const RunParameters p     = read_run_parameters_from_string(text);
    const auto          model = rockcut_tests::make_model<dim>(p, comm);
    const auto   report = erode<dim>(*model, p, [&slit](const Point<dim> &c) {
      return slit.in_slit(c) || slit.in_channel(c);
    });
    const auto   flags  = count_flags(*model);
    const double h_dim  = std::pow(slit.h, dim - 1); // a face node's area
    log.check(tag + ": the slit's cells are eroded",
              report.failed_cells > 0 && flags[0] == report.failed_cells);
    log.check(tag + (slit.vented ? ": every eroded cell is vented" :
                                   ": no eroded cell is vented"),
              flags[1] == (slit.vented ? flags[0] : 0));

    const material::RockLaw law = material::make_rock_law(p.material);
    const auto              assembler_pointer =
      rockcut_tests::make_assembler<dim>(*model, law, p);
    auto                         &assembler = *assembler_pointer;
    TrilinosWrappers::MPI::Vector u(model->owned, model->relevant, comm);
    TrilinosWrappers::MPI::Vector condensed(model->owned, comm);
    const double r0       = free_residual(*model, assembler, u, condensed);
    const auto   on_faces = [&slit](const Point<dim> &x) {
      return slit.on_faces(x);
    };
    const auto load =
      nodal_norm_range<dim>(*model, assembler.confining_load(), on_faces);
    if (slit.vented)
      {
        log.check_relative(tag + ": the slit's face nodes carry p h^(dim-1) "
                                 "(smallest)",
                           load.first,
                           p_confining * h_dim,
                           1e-12);
        log.check_relative(tag + ": the slit's face nodes carry p h^(dim-1) "
                                 "(largest)",
                           load.second,
                           p_confining * h_dim,
                           1e-12);
        log.check_below(tag + ": the geostatic state is in equilibrium "
                              "(free residual / p h^(dim-1))",
                        r0 / (p_confining * h_dim),
                        1e-10);
      }
    else
      {
        log.check(tag + ": the slit's face nodes carry no pressure load",
                  load.second == 0 && load.first == 0);
        // The switch: without the hold-down the same faces carry p.
        model->chip_hold_down = false;
        model->update_vented_cells();
        free_residual(*model, assembler, u, condensed);
        const auto drained =
          nodal_norm_range<dim>(*model, assembler.confining_load(), on_faces);
        log.check_relative(tag + ": without the hold-down they carry "
                                 "p h^(dim-1)",
                           drained.second,
                           p_confining * h_dim,
                           1e-12);
        model->chip_hold_down = true;
        model->update_vented_cells();
      }

    TrilinosWrappers::MPI::Vector solution;
    const auto newton = solve<dim>(*model, p, assembler, solution, u);
    log.check(tag + ": Newton converges", newton.converged, newton.failure);
    log.check_below(tag + ": equilibrium (free residual / p h^(dim-1))",
                    free_residual(*model, assembler, u, condensed) /
                      (p_confining * h_dim),
                    1e-8);
    Point<dim> below = slit.centre;
    below[1] -= slit.h;
    const double opening = vertex_value(*model, u, slit.centre, 1) -
                           vertex_value(*model, u, below, 1);
    if (slit.vented)
      log.check_below(tag + ": no displacement (max |u| E / (p a))",
                      solution.linfty_norm() * youngs / (p_confining * slit.a),
                      1e-10);
    else
      log.check(tag + ": the slit closes", opening < 0);
    return opening;
  }
} // namespace

namespace
{
  /**
   * Distance from @p c to the axis of the hooked channel of (c): it enters
   * from the top among coarse cells, turns into the refined band at the
   * hook's bottom and ends inside the band.
   */
  double
  distance_to_hook(const Point<2> &c)
  {
    const std::array<Point<2>, 4> hook     = {{Point<2>(3.125e-3, 0),
                                               Point<2>(3.125e-3, -1.375e-3),
                                               Point<2>(1.625e-3, -1.375e-3),
                                               Point<2>(1.625e-3, -0.625e-3)}};
    double                        distance = std::numeric_limits<double>::max();
    for (unsigned int k = 0; k + 1 < hook.size(); ++k)
      {
        const Tensor<1, 2> along = hook[k + 1] - hook[k];
        const double       t =
          std::clamp((c - hook[k]) * along / along.norm_square(), 0.0, 1.0);
        distance = std::min(distance, c.distance(hook[k] + t * along));
      }
    return distance;
  }

  /**
   * Which sealed region of (c) the cell centre @p c is in: 0 a coarse
   * pocket, 1 a fine pocket, 2 a coarse cell touching the channel only at
   * a corner; -1 none.
   */
  int
  sealed_region(const Point<2> &c)
  {
    const std::array<Point<2>, 3> centres = {{Point<2>(3.625e-3, -0.875e-3),
                                              Point<2>(0.6875e-3, -0.4375e-3),
                                              Point<2>(3.375e-3, -1.625e-3)}};
    for (unsigned int k = 0; k < centres.size(); ++k)
      if (c.distance(centres[k]) < 0.05e-3)
        return k;
    return -1;
  }

  /** What (c) expects of a cell: 0 intact, 1 sealed, 3 vented. */
  int
  expected_code(const Point<2> &c)
  {
    if (distance_to_hook(c) < 0.1e-3)
      return 3;
    return sealed_region(c) >= 0 ? 1 : 0;
  }

  /** The owned cells as (x, y, level, eroded + 2 vented), flattened. */
  std::vector<double>
  cell_records(const solver::FEModel<2> &model)
  {
    std::vector<double> records;
    for (const auto &cell : model.triangulation->active_cell_iterators())
      if (cell->is_locally_owned())
        records.insert(records.end(),
                       {cell->center()[0],
                        cell->center()[1],
                        double(cell->level()),
                        double(model.is_eroded(cell) +
                               2 * model.is_vented(cell))});
    return records;
  }

  /** @p records as sorted rows of four. */
  std::vector<std::array<double, 4>>
  sorted_rows(const std::vector<double> &records)
  {
    std::vector<std::array<double, 4>> rows(records.size() / 4);
    for (unsigned int i = 0; i < rows.size(); ++i)
      std::copy(records.begin() + 4 * i,
                records.begin() + 4 * i + 4,
                rows[i].begin());
    std::sort(rows.begin(), rows.end());
    return rows;
  }

  /** The geostatic residual of (c) at u = 0 away from and at sealed cells. */
  void
  check_equilibrium_except_sealed(rockcut_tests::Log  &log,
                                  solver::FEModel<2>  &model,
                                  const RunParameters &p)
  {
    const material::RockLaw law = material::make_rock_law(p.material);
    const auto              assembler_pointer =
      rockcut_tests::make_assembler<2>(model, law, p);
    auto                         &assembler = *assembler_pointer;
    TrilinosWrappers::MPI::Vector u(model.owned, model.relevant, model.comm);
    TrilinosWrappers::MPI::Vector condensed(model.owned, model.comm);
    free_residual(model, assembler, u, condensed);
    std::set<types::global_dof_index>    sealed;
    std::vector<types::global_dof_index> dofs(model.fe.n_dofs_per_cell());
    for (const auto &cell : model.dof_handler.active_cell_iterators())
      if (!cell->is_artificial() && model.is_eroded(cell) &&
          !model.is_vented(cell))
        {
          cell->get_dof_indices(dofs);
          sealed.insert(dofs.begin(), dofs.end());
        }
    double away = 0, at = 0;
    for (const auto dof : model.owned)
      {
        double &largest = sealed.count(dof) ? at : away;
        largest         = std::max(largest, std::abs(condensed[dof]));
      }
    const double scale = p_confining * 0.125e-3;
    log.check_below("(c) geostatic equilibrium away from the sealed cells "
                    "(largest free residual / p h)",
                    Utilities::MPI::max(away, model.comm) / scale,
                    1e-8);
    log.check("(c) and not at the sealed cells' nodes (> 0.1 p h)",
              Utilities::MPI::max(at, model.comm) > 0.1 * scale);
  }

  /** Case (c): the flags on a mesh with hanging nodes, on 2 ranks and 1. */
  void
  partition_case(rockcut_tests::Log &log)
  {
    const MPI_Comm      comm = MPI_COMM_WORLD;
    const RunParameters p    = read_run_parameters_from_string(
      rockcut_tests::small_sample_2d() + material_parameters());
    const auto model  = rockcut_tests::make_model<2>(p, comm);
    const auto region = [](const Point<2> &c) { return expected_code(c) > 0; };
    const auto report = erode<2>(*model, p, region);
    log.check("(c) the mesh has hanging nodes",
              Utilities::MPI::max(model->hanging_nodes.n_constraints(), comm) >
                0);
    log.check("(c) no loose fragment", report.fragment_cells == 0);

    unsigned int                wrong = 0, vented_owned = 0;
    std::array<unsigned int, 3> sealed_cells = {{0, 0, 0}};
    int                         finest = 0, coarsest = 100;
    for (const auto &cell : model->triangulation->active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const int code = model->is_eroded(cell) + 2 * model->is_vented(cell);
          wrong += code != expected_code(cell->center());
          vented_owned += model->is_vented(cell);
          if (expected_code(cell->center()) == 3)
            {
              finest   = std::max(finest, cell->level());
              coarsest = std::min(coarsest, cell->level());
            }
          const int region = sealed_region(cell->center());
          if (region >= 0)
            ++sealed_cells[region];
        }
    log.check("(c) the channel has cells of two refinement levels",
              Utilities::MPI::max(finest, comm) ==
                Utilities::MPI::min(coarsest, comm) + 1);
    for (unsigned int k = 0; k < 3; ++k)
      log.check("(c) sealed region " + std::to_string(k) + " has a cell",
                Utilities::MPI::sum(sealed_cells[k], comm) > 0);
    log.check("(c) both ranks own vented cells",
              Utilities::MPI::min(vented_owned, comm) > 0);
    log.check(
      "(c) the flags are the expected ones: channel vented, pockets and "
      "corner cell sealed",
      Utilities::MPI::sum(wrong, comm) == 0);
    check_equilibrium_except_sealed(log, *model, p);

    const auto gathered = Utilities::MPI::gather(comm, cell_records(*model), 0);
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      {
        const auto serial = rockcut_tests::make_model<2>(p, MPI_COMM_SELF);
        erode<2>(*serial, p, region);
        std::vector<double> all;
        for (const auto &part : gathered)
          all.insert(all.end(), part.begin(), part.end());
        const auto parallel_rows = sorted_rows(all);
        const auto serial_rows   = sorted_rows(cell_records(*serial));
        bool       same          = parallel_rows.size() == serial_rows.size();
        for (unsigned int i = 0; same && i < serial_rows.size(); ++i)
          same = std::abs(parallel_rows[i][0] - serial_rows[i][0]) < 1e-12 &&
                 std::abs(parallel_rows[i][1] - serial_rows[i][1]) < 1e-12 &&
                 parallel_rows[i][2] == serial_rows[i][2] &&
                 parallel_rows[i][3] == serial_rows[i][3];
        log.check("(c) the same eroded and vented flags on 2 ranks as on 1",
                  same);
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  rockcut_tests::Log               log;

  const std::string block_2d = block_parameters(2, 8, 4, 1, 0.0625);
  const Slit<2>     slit_2d{Point<2>(4e-3, -2e-3), 0.5e-3, 0.0625e-3, false};
  const double closure = slit_case<2>(log, block_2d, slit_2d, "(a) 2D sealed");
  const double griffith =
    -4 * p_confining * slit_2d.a * (1 - poisson * poisson) / youngs;
  log.check_relative("(a) 2D: the slit closes by 4 p a (1 - nu^2)/E",
                     closure,
                     griffith,
                     0.1);
  Slit<2> open_2d = slit_2d;
  open_2d.vented  = true;
  slit_case<2>(log, block_2d, open_2d, "(b) 2D vented");

  const std::string block_3d = block_parameters(3, 3, 2, 3, 0.25);
  const Slit<3> slit_3d{Point<3>(1.5e-3, -1e-3, 0), 0.75e-3, 0.25e-3, false};
  slit_case<3>(log, block_3d, slit_3d, "(a) 3D sealed");
  Slit<3> open_3d = slit_3d;
  open_3d.vented  = true;
  slit_case<3>(log, block_3d, open_3d, "(b) 3D vented");

  partition_case(log);
  return log.exit_code();
}
