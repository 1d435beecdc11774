#include <deal.II/base/utilities.h>

#include <rockcut/explicit/explicit_report.h>
#include <rockcut/explicit/explicit_run.h>
#include <rockcut/geometry/pdc_cutter.h>
#include <rockcut/geometry/refinement_zones.h>
#include <rockcut/material/rock_material.h>
#include <rockcut/postprocess/output_directory.h>
#include <rockcut/postprocess/run_report.h>
#include <rockcut/solver/cut_metrics.h>
#include <rockcut/solver/engine_registry.h>

namespace rockcut
{
  namespace explicit_dynamics
  {
    namespace
    {
      /** The groove band of the refinement: where cells may erode. */
      template <int dim>
      BoundingBox<dim>
      groove_band(const RunParameters               &p,
                  const geometry::ObstaclePath<dim> &path,
                  const geometry::Obstacle<dim>     &obstacle)
      {
        return geometry::make_refinement_zones(p.refinement, path, obstacle)
          .front()
          .box;
      }

      /**
       * Remove the groove that the cutter's profile swept from the face
       * x = 0 to its start at the depth (Cutter/Pre-cut groove) from
       * @p erosion's model:
       * a vertex is swept when the ray from it along the cut direction hits
       * the cutter at its start and it lies above the cutter's lowest
       * point. Returns the cells removed.
       */
      template <int dim>
      unsigned int
      remove_precut_groove(const RunParameters               &p,
                           geometry::Obstacle<dim>           &obstacle,
                           const geometry::ObstaclePath<dim> &path,
                           solver::Erosion<dim>              &erosion,
                           const double                       h_min)
      {
        if (!p.cutter.pre_cut_groove)
          return 0;
        // The cut starts at the depth (load parameter 1).
        obstacle.set_translation(path.translation(1));
        const double lowest = obstacle.translation()[1] + 1e-3 * h_min;
        return erosion.remove_swept([&](const Point<dim> &x) {
          return x[1] > lowest &&
                 std::isfinite(obstacle.distance_along(x, path.direction()));
        });
      }

      /**
       * Switch on the crushed particles of @p dynamics with the contact
       * values of @p p (doc/explicit.md, "Crushed particles").
       */
      template <int dim>
      void
      enable_particles(const RunParameters               &p,
                       ExplicitDynamics<dim>             &dynamics,
                       geometry::Obstacle<dim>           &obstacle,
                       const geometry::ObstaclePath<dim> &path)
      {
        // Crushed rock slides on crushed rock and on the rock at the
        // residual friction angle.
        const double residual =
          p.material.softening.residual_friction_angle >= 0 ?
            p.material.softening.residual_friction_angle :
            p.material.yield.friction_angle;
        ParticleContactParameters contact;
        contact.stiffness       = p.explicit_solver.particle_stiffness;
        contact.damping_ratio   = p.explicit_solver.particle_damping_ratio;
        contact.cutter_friction = p.contact.friction_coefficient;
        contact.rock_friction   = std::tan(residual);
        contact.escape_height   = p.explicit_solver.particle_escape_height;
        contact.mud_pressure    = p.explicit_solver.particle_mud_pressure;
        contact.area_fraction   = p.explicit_solver.particle_area_fraction;
        dynamics.enable_crushed_particles(
          contact,
          p.contact.boundaries,
          solver::swept_box(obstacle, path, p.contact.search_margin));
      }

      /**
       * The crushed particles of @p dynamics as the output writes them,
       * with their velocity relative to the cutter.
       */
      template <int dim>
      std::vector<postprocess::ParticleRecord<dim>>
      particle_records(const ExplicitDynamics<dim> &dynamics)
      {
        std::vector<postprocess::ParticleRecord<dim>> records;
        for (const auto &p : dynamics.crushed_particles()->state())
          records.push_back({p.x,
                             p.radius,
                             p.v,
                             p.v - dynamics.cutter_velocity(),
                             p.force,
                             p.id});
        return records;
      }

      /** The explicit engine registered for 'Solver/Time integration'. */
      const bool registered = solver::register_cutting_engine(
        solver::TimeIntegration::explicit_dynamics,
        [](const RunParameters &p, const MPI_Comm comm, const bool files) {
          return run_explicit(p, comm, files);
        });
    } // namespace

    template <int dim>
    ExplicitCycle<dim>::ExplicitCycle(const RunParameters &p,
                                      const MPI_Comm       comm,
                                      const unsigned int   cycle)
      : obstacle(geometry::make_obstacle<dim>(p.obstacle, p.cutter))
      , path(geometry::make_obstacle_path<dim>(p.obstacle, p.cutter))
      , model(comm,
              p,
              geometry::make_refinement_zones(p.refinement, path, *obstacle),
              cycle)
      , law(material::make_rock_law(p.material))
      , erosion(p.erosion,
                model,
                p.material.damage.max_damage,
                geometry::boundary_id::bottom,
                groove_band(p, path, *obstacle))
      , precut_cells(
          remove_precut_groove(p, *obstacle, path, erosion, model.h_min))
      , motion(path,
               p.loading.cutter_speed,
               p.explicit_solver.ramp_time,
               !p.boundary.geostatic_initial_stress,
               p.cutter.pre_cut_groove)
      , dynamics(model,
                 law,
                 p.material.density,
                 p.explicit_solver,
                 p.boundary.initial_stress(),
                 p.boundary.confining_pressure,
                 p.boundary.pressure_boundaries(dim),
                 obstacle.get(),
                 &motion,
                 p.contact.boundaries,
                 solver::swept_box(*obstacle, path, p.contact.search_margin),
                 p.contact.friction_coefficient)
    {
      dynamics.set_friction_on_total_normal_stress(
        p.contact.friction_on_total_normal_stress);
      if (const auto *cutter =
            dynamic_cast<const geometry::PDCCutter<dim> *>(obstacle.get()))
        dynamics.set_cutter_parts(CutterPartSorter<dim>(
          cutter->axis(),
          cutter->face_up(),
          p.cutter.chamfer_size > 0 ? p.cutter.chamfer_angle : 0.0));
      if (p.explicit_solver.crushed_particles)
        enable_particles(p, dynamics, *obstacle, path);
    }

    template <int dim>
    ExplicitSimulator<dim>::ExplicitSimulator(const RunParameters &parameters,
                                              const MPI_Comm       comm,
                                              const bool           write_files)
      : RunFrame(parameters, comm, write_files)
    {}

    template <int dim>
    solver::RunResult
    ExplicitSimulator<dim>::run()
    {
      prepare_directory();
      const solver::RunResult result =
        postprocess::run_cycles(parameters,
                                comm,
                                pcout,
                                directory,
                                [this](const unsigned int cycle,
                                       solver::RunResult &r) {
                                  run_cycle(cycle, r);
                                });
      postprocess::print_results(pcout, parameters, result);
      print_explicit_results(pcout, parameters, result);
      if (!parameters.output.test_output)
        timer.print_summary();
      return result;
    }

    template <int dim>
    void
    ExplicitSimulator<dim>::open_files(const ExplicitCycle<dim> &c,
                                       const unsigned int        cycle)
    {
      const std::string suffix = parameters.refinement.n_cycles > 1 ?
                                   "-cycle" + std::to_string(cycle) :
                                   "";
      const bool        root   = Utilities::MPI::this_mpi_process(comm) == 0;
      if (write_files && root)
        {
          forces_file = std::make_unique<postprocess::ForcesFile>(
            directory + "forces" + suffix + ".csv");
          energy_file = std::make_unique<EnergyFile>(directory + "energy" +
                                                     suffix + ".csv");
        }
      if (write_files)
        visualization =
          std::make_unique<postprocess::Visualization<dim>>(parameters.output,
                                                            directory);
      // The particles' files follow the solution files (one set per
      // directory, in either format).
      particle_output.reset();
      if (write_files && c.dynamics.crushed_particles() &&
          parameters.output.format != postprocess::VisualizationFormat::none)
        particle_output =
          std::make_unique<postprocess::ParticleOutput<dim>>(directory);
    }

    template <int dim>
    void
    ExplicitSimulator<dim>::run_cycle(const unsigned int cycle,
                                      solver::RunResult &result)
    {
      std::unique_ptr<ExplicitCycle<dim>> owned;
      {
        TimerOutput::Scope scope(timer, "Setup");
        owned = std::make_unique<ExplicitCycle<dim>>(parameters, comm, cycle);
        owned->dynamics.initialize();
      }
      ExplicitCycle<dim> &c = *owned;
      result.n_dofs         = c.model.dof_handler.n_dofs();
      result.n_cells        = c.model.triangulation->n_global_active_cells();
      result.h_min          = c.model.h_min;
      result.steps.clear();
      result.checks.clear();
      result.metrics.clear();
      records.clear();
      postprocess::print_cycle_header(pcout,
                                      parameters,
                                      cycle,
                                      result.n_cells,
                                      result.n_dofs,
                                      c.dynamics.contact()->n_candidates(),
                                      comm);
      print_explicit_header(pcout, parameters, c.dynamics, c.motion);
      if (parameters.cutter.pre_cut_groove)
        pcout << "  pre-cut groove: " << c.precut_cells
              << " cells removed before the first step" << std::endl;
      open_files(c, cycle);
      advance(c, result);
      result.window = postprocess::steady_window(
        result.steps,
        c.path.length(),
        parameters.output.steady_window_start,
        solver::nominal_cut_area<dim>(parameters),
        solver::cut_span<dim>(parameters, c.path, c.motion.stop_distance()));
      add_explicit_results(parameters,
                           records,
                           c.dynamics.mass_scaling(),
                           result);
      if (c.erosion.enabled())
        add_removal_metrics(c.erosion, result);
      postprocess::CycleRecord cycle_record;
      cycle_record.cycle  = cycle;
      cycle_record.n_dofs = result.n_dofs;
      cycle_record.contact_force =
        result.steps.empty() ? 0.0 : result.steps.back().normal_force;
      result.cycles.push_back(cycle_record);
    }

    template <int dim>
    void
    ExplicitSimulator<dim>::advance(ExplicitCycle<dim> &c,
                                    solver::RunResult  &result)
    {
      const ExplicitParameters &e   = parameters.explicit_solver;
      const double              end = c.motion.end_time();
      while (c.dynamics.time() < end * (1 - 1e-12))
        {
          {
            TimerOutput::Scope scope(timer, "Time steps");
            c.dynamics.step();
          }
          const unsigned int n = c.dynamics.n_steps();
          if (n % e.erosion_interval == 0)
            erode(c);
          const bool last = !(c.dynamics.time() < end * (1 - 1e-12));
          if (n % e.output_interval == 0 || last)
            record(c, result);
        }
    }

    template <int dim>
    void
    ExplicitSimulator<dim>::erode(ExplicitCycle<dim> &c)
    {
      TimerOutput::Scope scope(timer, "Erosion");
      if (!c.erosion.enabled())
        {
          c.dynamics.update_mass();
          return;
        }
      const solver::ErosionReport removed = c.erosion.erode(
        [&c](const auto &cell) { return c.dynamics.cell_shape(cell); });
      if (removed.fragment_cells > 0 ||
          (removed.removed_anything() && !parameters.output.test_output))
        pcout << "    step " << c.dynamics.n_steps() << ": "
              << removed.failed_cells << " failed cells ("
              << removed.distortion_cells << " by the mesh controls), "
              << removed.fragment_cells << " cells of loose fragments removed ("
              << removed.fragment_volume << (dim == 2 ? " m^2" : " m^3") << ")"
              << std::endl;
      if (removed.removed_anything())
        c.dynamics.update_after_removal();
      else
        c.dynamics.update_mass();
    }

    template <int dim>
    void
    ExplicitSimulator<dim>::record(ExplicitCycle<dim> &c,
                                   solver::RunResult  &result)
    {
      TimerOutput::Scope         scope(timer, "Output");
      const IntervalSummary<dim> interval = c.dynamics.interval_summary();
      const double               t        = c.dynamics.time();
      // The record's forces are the interval's means: they are placed at
      // the interval's mean position of the obstacle.
      const double load = interval.steps > 0 ? interval.mean_load_parameter :
                                               c.motion.load_parameter(t);
      const solver::ObstacleForces f =
        solver::force_components(interval.mean_force, c.path, parameters);
      const OperatorTotals   &update = c.dynamics.last_update();
      postprocess::StepRecord r;
      r.step = result.steps.size() + 1;
      solver::set_position(r, c.path, load);
      r.cutting_force         = f.cutting;
      r.normal_force          = f.normal;
      r.lateral_force         = f.lateral;
      r.cutting_force_relaxed = f.cutting;
      r.normal_force_relaxed  = f.normal;
      r.lateral_force_relaxed = f.lateral;
      r.active_set_size       = interval.contact_nodes;
      r.stick_nodes           = interval.stick_nodes;
      r.plastic_points = Utilities::MPI::sum(update.plastic_points, comm);
      r.max_relative_yield =
        Utilities::MPI::max(update.max_relative_yield, comm);
      r.max_penetration  = interval.max_penetration;
      const double width = dim == 2 ? parameters.sample.width : 1.0;
      r.eroded_volume    = c.erosion.eroded_volume() * width;
      if (r.eroded_volume > 0)
        r.eroded_volume_below_floor =
          solver::eroded_volume_below(c.model,
                                      -parameters.cutter.depth_of_cut) *
          width;
      r.distortion_cells = c.erosion.distortion_cells();
      result.steps.push_back(r);

      ExplicitRecord x;
      x.time                    = t;
      x.steps                   = c.dynamics.n_steps();
      x.energy                  = c.dynamics.energies().scaled(width);
      x.interval_steps          = interval.steps;
      x.contact_steps           = interval.contact_steps;
      x.time_step               = c.dynamics.time_step();
      x.corner_depth            = interval.corner_depth;
      x.buried_corner_steps     = interval.buried_corner_steps;
      x.particles               = interval.particles;
      x.particles_created       = interval.particles_created;
      x.particles_through_faces = interval.particles_through_faces;
      x.particles_area_fraction = interval.particles_area_fraction;
      if (const CutterPartSorter<dim> *sorter = c.dynamics.cutter_parts())
        for (unsigned int k = 0; k < n_cutter_parts; ++k)
          {
            const Tensor<1, dim>        &on_rock = interval.mean_parts.force[k];
            const solver::ObstacleForces part =
              solver::force_components(on_rock, c.path, parameters);
            x.parts.push_back({part.cutting,
                               part.normal,
                               width * (on_rock * sorter->nominal_normal(k)),
                               -width * (on_rock * sorter->up_tangent(k))});
          }
      records.push_back(x);
      if (forces_file)
        forces_file->write(r);
      if (energy_file)
        energy_file->write(x.steps, t, c.motion.load_parameter(t), x.energy);
      print_explicit_record(pcout, parameters, r, x);
      const unsigned int every = parameters.output.interval;
      const bool         last  = !(t < c.motion.end_time() * (1 - 1e-12));
      if (visualization &&
          (last || (every > 0 && result.steps.size() % every == 0)))
        visualize(c, result.steps.size());
    }

    template <int dim>
    void
    ExplicitSimulator<dim>::visualize(ExplicitCycle<dim> &c,
                                      const unsigned int  record_number)
    {
      const auto                   &layout = c.dynamics.dof_layout();
      const auto                   &u      = c.dynamics.displacement();
      TrilinosWrappers::MPI::Vector owned(c.model.owned, comm);
      for (const auto dof : c.model.owned)
        owned[dof] = u.local_element(layout.local_index(dof));
      owned.compress(VectorOperation::insert);
      TrilinosWrappers::MPI::Vector solution(c.model.owned,
                                             c.model.relevant,
                                             comm);
      solution = owned;
      solver::ContactState<dim>     state{{},
                                      {},
                                      contact::ContactActiveSet<dim>(0, 0),
                                      parameters.obstacle.direction};
      TrilinosWrappers::MPI::Vector contact_force;
      c.dynamics.contact()->fill_state(state, contact_force);
      visualization->write(c.model,
                           solution,
                           state,
                           contact_force,
                           record_number,
                           c.motion.load_parameter(c.dynamics.time()));
      if (particle_output)
        particle_output->write(particle_records(c.dynamics),
                               record_number,
                               c.motion.load_parameter(c.dynamics.time()),
                               comm);
    }

    solver::RunResult
    run_explicit(const RunParameters &parameters,
                 const MPI_Comm       comm,
                 const bool           write_files)
    {
      (void)registered;
      if (parameters.dimension == 2)
        return ExplicitSimulator<2>(parameters, comm, write_files).run();
      return ExplicitSimulator<3>(parameters, comm, write_files).run();
    }

    template struct ExplicitCycle<2>;
    template struct ExplicitCycle<3>;
    template class ExplicitSimulator<2>;
    template class ExplicitSimulator<3>;
  } // namespace explicit_dynamics
} // namespace rockcut
