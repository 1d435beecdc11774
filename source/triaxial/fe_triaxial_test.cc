#include <deal.II/base/function.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/fe/fe_values.h>

#include <deal.II/grid/grid_generator.h>

#include <deal.II/numerics/vector_tools.h>

#include <rockcut/solver/fe_model.h>
#include <rockcut/solver/linear_solver.h>
#include <rockcut/solver/mechanics_assembler.h>
#include <rockcut/triaxial/fe_triaxial_test.h>

#include <cmath>
#include <stdexcept>

namespace rockcut
{
  namespace triaxial
  {
    namespace
    {
      using namespace dealii;

      /** Boundary ids of GridGenerator::cylinder. */
      constexpr types::boundary_id mantle = 0, base = 1, top = 2;

      /** The mask of the axial (x) displacement component. */
      ComponentMask
      axial_component()
      {
        return ComponentMask({true, false, false});
      }

      /** The hexahedral cylinder of the specimen, axis x, centred at 0. */
      std::unique_ptr<parallel::DistributedTriangulationBase<3>>
      make_specimen(const TriaxialParameters &p, const MPI_Comm comm)
      {
        auto mesh =
          std::make_unique<parallel::distributed::Triangulation<3>>(comm);
        GridGenerator::cylinder(*mesh,
                                p.specimen_diameter / 2,
                                p.specimen_length / 2);
        mesh->refine_global(p.specimen_refinements);
        return mesh;
      }

      /**
       * The base platen (u_x = 0) and the pins against rigid motion that a
       * homogeneous solution satisfies: u_y = u_z = 0 at the base's centre,
       * u_y = 0 at its mantle node (0, R) of the y-z plane.
       */
      void
      add_specimen_supports(const DoFHandler<3>       &dof_handler,
                            const TriaxialParameters  &p,
                            AffineConstraints<double> &constraints)
      {
        VectorTools::interpolate_boundary_values(dof_handler,
                                                 base,
                                                 Functions::ZeroFunction<3>(3),
                                                 constraints,
                                                 axial_component());
        const double radius = p.specimen_diameter / 2;
        const double tol    = 1e-6 * radius;
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (!cell->is_artificial())
            for (const unsigned int v : cell->vertex_indices())
              {
                const Point<3> &x = cell->vertex(v);
                if (std::abs(x[0] + p.specimen_length / 2) > tol ||
                    std::abs(x[1]) > tol)
                  continue;
                if (std::abs(x[2]) < tol)
                  for (const unsigned int c : {1u, 2u})
                    constraints.add_line(cell->vertex_dof_index(v, c));
                else if (std::abs(x[2] - radius) < tol)
                  constraints.add_line(cell->vertex_dof_index(v, 1));
              }
      }

      /**
       * The loaded specimen: the FE model with its assembler and linear
       * solver, and the displacement of the top platen.
       */
      class LoadedSpecimen
      {
      public:
        LoadedSpecimen(const RunParameters     &parameters,
                       const material::RockLaw &law,
                       const double             confinement,
                       const MPI_Comm           comm)
          : parameters(parameters)
          , model(comm,
                  make_specimen(parameters.triaxial, comm),
                  parameters.discretization.polynomial_degree,
                  [p = parameters.triaxial](const DoFHandler<3>       &dh,
                                            AffineConstraints<double> &c) {
                    add_specimen_supports(dh, p, c);
                  })
          , assembler(model,
                      law,
                      -confinement * unit_symmetric_tensor<3>(),
                      confinement,
                      {mantle},
                      parameters.solver.apex_stiffness)
          , linear(parameters.solver,
                   solver::rigid_body_modes(model.mapping,
                                            model.dof_handler,
                                            model.owned,
                                            comm))
          , solution(model.owned, comm)
          , ghosted(model.owned, model.relevant, comm)
          , residual(model.owned, comm)
          , condensed(model.owned, comm)
        {
          model.reinit_matrix(matrix);
          assembler.set_time_increment(0);
          residual_norm(solution); // the confined state's stresses
        }

        /**
         * Move the top platen to u_x = @p target and solve; on success
         * commit the history and return true, else restore the last
         * converged state and return false.
         */
        bool
        advance(const double target)
        {
          const TrilinosWrappers::MPI::Vector start = solution;
          double                              moved = top_displacement;
          const auto                         &s     = parameters.solver;
          for (unsigned int iteration = 0;; ++iteration)
            {
              const double norm  = residual_norm(solution);
              const double scale = residual.l2_norm();
              if (!std::isfinite(norm))
                break;
              if (moved == target && (norm <= s.relative_tolerance * scale ||
                                      norm <= s.absolute_tolerance))
                {
                  model.commit_history();
                  top_displacement = target;
                  return true;
                }
              if (iteration == s.max_newton_iterations)
                break;
              const TrilinosWrappers::MPI::Vector update =
                newton_update(target - moved);
              const double step =
                moved == target ? line_search(update, norm) : 1.0;
              solution.add(step, update);
              moved = target;
            }
          solution = start;
          model.reset_trial_history();
          return false;
        }

        /** Volume averages of the last converged state. */
        material::TriaxialPoint
        averages() const;

        /** The top platen's axial displacement, m. */
        double top_displacement = 0;

      private:
        /**
         * The free residual norm at @p displacement: the residual with the
         * platens' and pins' rows removed. Records the trial history.
         */
        double
        residual_norm(const TrilinosWrappers::MPI::Vector &displacement)
        {
          ghosted = displacement;
          assembler.assemble_residual(ghosted, 1.0, residual);
          assembler.condense_residual(platen_constraints(0), condensed);
          return condensed.l2_norm();
        }

        /** Supports, and the top moving axially by @p top_motion. */
        AffineConstraints<double>
        platen_constraints(const double top_motion) const
        {
          AffineConstraints<double> constraints(model.relevant);
          constraints.merge(model.supports);
          VectorTools::interpolate_boundary_values(
            model.dof_handler,
            top,
            Functions::ConstantFunction<3>(top_motion, 3),
            constraints,
            axial_component());
          constraints.close();
          return constraints;
        }

        /** The Newton update with the top moving by @p top_motion. */
        TrilinosWrappers::MPI::Vector
        newton_update(const double top_motion)
        {
          const AffineConstraints<double> constraints =
            platen_constraints(top_motion);
          TrilinosWrappers::MPI::Vector rhs(model.owned, model.comm);
          TrilinosWrappers::MPI::Vector update(model.owned, model.comm);
          assembler.assemble_system(ghosted, 1.0, constraints, matrix, rhs);
          linear.rebuild_next();
          linear.solve(matrix, update, rhs, 1e-8);
          constraints.distribute(update);
          return update;
        }

        /**
         * Halve the step along @p update until the free residual falls
         * below (1 - 1e-4 step) @p norm; return the best step tried.
         */
        double
        line_search(const TrilinosWrappers::MPI::Vector &update,
                    const double                         norm)
        {
          double best_step = 1, best_norm = -1;
          for (unsigned int k = 0; k <= parameters.solver.line_search_steps;
               ++k)
            {
              const double                  step  = std::pow(0.5, k);
              TrilinosWrappers::MPI::Vector trial = solution;
              trial.add(step, update);
              const double trial_norm = residual_norm(trial);
              if (best_norm < 0 || trial_norm < best_norm)
                {
                  best_norm = trial_norm;
                  best_step = step;
                }
              if (trial_norm <= (1 - 1e-4 * step) * norm)
                break;
            }
          return best_step;
        }

        const RunParameters           &parameters;
        solver::FEModel<3>             model;
        solver::MechanicsAssembler<3>  assembler;
        solver::LinearSolver           linear;
        TrilinosWrappers::SparseMatrix matrix;
        TrilinosWrappers::MPI::Vector  solution;
        TrilinosWrappers::MPI::Vector  ghosted;
        TrilinosWrappers::MPI::Vector  residual;
        TrilinosWrappers::MPI::Vector  condensed;
      };

      material::TriaxialPoint
      LoadedSpecimen::averages() const
      {
        FEValues<3>                        values(model.mapping,
                           model.fe,
                           model.quadrature,
                           update_gradients | update_JxW_values);
        const FEValuesExtractors::Vector   u(0);
        std::vector<SymmetricTensor<2, 3>> strains(model.quadrature.size());
        // volume, strain (6), stress (6), damage, plastic strain
        std::vector<double> sums(15, 0.0);
        for (const auto &cell : model.dof_handler.active_cell_iterators())
          if (cell->is_locally_owned())
            {
              values.reinit(cell);
              values[u].get_function_symmetric_gradients(ghosted, strains);
              const auto history = model.history(cell);
              for (unsigned int q = 0; q < strains.size(); ++q)
                {
                  const double JxW = values.JxW(q);
                  sums[0] += JxW;
                  for (unsigned int k = 0; k < 6; ++k)
                    {
                      const auto ij =
                        SymmetricTensor<2, 3>::unrolled_to_component_indices(k);
                      sums[1 + k] += strains[q][ij] * JxW;
                      sums[7 + k] += history[q]->stress[ij] * JxW;
                    }
                  sums[13] += history[q]->committed.damage.damage * JxW;
                  sums[14] +=
                    history[q]->committed.equivalent_plastic_strain * JxW;
                }
            }
        const int ierr = MPI_Allreduce(MPI_IN_PLACE,
                                       sums.data(),
                                       static_cast<int>(sums.size()),
                                       MPI_DOUBLE,
                                       MPI_SUM,
                                       model.comm);
        AssertThrowMPI(ierr);
        for (unsigned int k = 1; k < sums.size(); ++k)
          sums[k] /= sums[0];
        // unrolled order: xx, yy, zz, xy, xz, yz
        material::TriaxialPoint point;
        point.axial_strain        = -sums[1];
        point.lateral_strain      = -(sums[2] + sums[3]) / 2;
        point.volumetric_strain   = -(sums[1] + sums[2] + sums[3]);
        point.axial_stress        = -sums[7];
        point.lateral_stress      = -(sums[8] + sums[9]) / 2;
        point.deviatoric_stress   = point.axial_stress - point.lateral_stress;
        point.state.damage.damage = sums[13];
        point.state.equivalent_plastic_strain = sums[14];
        return point;
      }
    } // namespace

    TriaxialCurve
    run_fe_triaxial_test(const RunParameters     &parameters,
                         const material::RockLaw &law,
                         const double             confinement,
                         const MPI_Comm           comm)
    {
      const TriaxialParameters &p = parameters.triaxial;
      LoadedSpecimen            specimen(parameters, law, confinement, comm);
      TriaxialCurve             curve;
      curve.confinement = confinement;
      curve.points.push_back(specimen.averages());
      const double step_shortening =
        p.max_axial_strain * p.specimen_length / p.n_steps;
      const unsigned int max_substeps = 1u << parameters.solver.max_cutbacks;
      for (unsigned int step = 1; step <= p.n_steps; ++step)
        {
          const double end = -step_shortening * step;
          for (unsigned int substeps = 1;; substeps *= 2)
            {
              const double start = specimen.top_displacement;
              bool         done  = true;
              for (unsigned int k = 1; k <= substeps && done; ++k)
                done = specimen.advance(start + (end - start) * k / substeps);
              if (done)
                break;
              if (substeps == max_substeps)
                throw std::runtime_error(
                  "the FE triaxial test at confinement " +
                  std::to_string(confinement / 1e6) +
                  " MPa did not converge at axial strain " +
                  std::to_string(-end / p.specimen_length) + " after " +
                  std::to_string(parameters.solver.max_cutbacks) +
                  " halvings of the increment");
            }
          curve.points.push_back(specimen.averages());
        }
      return curve;
    }
  } // namespace triaxial
} // namespace rockcut
