// The cutting run of 'Solver/Time integration = explicit': the model of
// the quasi-static run advanced by the explicit integrator, with erosion,
// the force records, energy.csv, visualization and the results.
#ifndef rockcut_explicit_explicit_run_h
#define rockcut_explicit_explicit_run_h

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>

#include <rockcut/explicit/explicit_dynamics.h>
#include <rockcut/material/rock_law.h>
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/postprocess/particle_output.h>
#include <rockcut/postprocess/results.h>
#include <rockcut/postprocess/visualization.h>
#include <rockcut/solver/erosion.h>
#include <rockcut/solver/fe_model.h>
#include <rockcut/solver/simulator.h>

#include <memory>
#include <string>
#include <vector>

namespace rockcut
{
  namespace explicit_dynamics
  {
    /**
     * Everything an explicit run holds on the mesh of one refinement
     * cycle: the obstacle and its path, the model (FEModel: mesh, dofs,
     * history, eroded flags), the rock law, the erosion, the prescribed
     * motion and the integrator.
     */
    template <int dim>
    struct ExplicitCycle
    {
      /** Build for @p p on @p comm with @p cycle extra refinements. */
      ExplicitCycle(const RunParameters &p,
                    const MPI_Comm       comm,
                    const unsigned int   cycle);

      std::unique_ptr<geometry::Obstacle<dim>> obstacle;
      geometry::ObstaclePath<dim>              path;
      solver::FEModel<dim>                     model;
      material::RockLaw                        law;
      solver::Erosion<dim>                     erosion;
      /** The cells of the pre-cut groove removed before the first step. */
      unsigned int          precut_cells;
      ObstacleMotion<dim>   motion;
      ExplicitDynamics<dim> dynamics;
    };

    /**
     * The interval's mean force on one part of the cutter (CutterPart),
     * N: its cutting and normal components, as the cut's, and the
     * components along the part's nominal normal (pressing the rock) and
     * up its profile (the rock's friction on the cutter).
     */
    struct PartForce
    {
      double cutting = 0, normal = 0, pressing = 0, sliding = 0;
    };

    /** What the records of an explicit run add to its StepRecords. */
    struct ExplicitRecord
    {
      /** The force by cutter part (empty without a PDC cutter). */
      std::vector<PartForce> parts;
      /** Time, s. */
      double time = 0;
      /** Time steps taken so far. */
      unsigned int steps = 0;
      /** The energies so far (in 2D times the sample width), J. */
      EnergyBalance energy;
      /** Steps of the record's interval, and those with contact. */
      unsigned int interval_steps = 0, contact_steps = 0;
      /** The time step at the record, s. */
      double time_step = 0;
      /** The deepest obstacle corner in the rock over the interval, m. */
      double corner_depth = 0;
      /** Steps of the interval with a corner inside a cell unseen. */
      unsigned int buried_corner_steps = 0;
      /** Crushed particles alive at the record, and made so far. */
      unsigned int particles = 0, particles_created = 0;
      /** Face contacts with a particle through the face (interval max). */
      unsigned int particles_through_faces = 0;
      /** The discs' area over their cells' (CrushedParticles). */
      double particles_area_fraction = 0;
    };

    /**
     * Runs the cutting history of a parameter set with explicit dynamics
     * (doc/explicit.md): the obstacle moves along its path at 'Loading/
     * Cutter speed'; every 'Solver/Explicit/Erosion interval' steps failed
     * cells are eroded; every 'Output interval' steps a force record (the
     * interval's mean forces) goes to forces.csv and the energies to
     * energy.csv. The results are those of the quasi-static Simulator
     * (steady window, MSE, aggressiveness, force angle, self-checks,
     * summary.json) plus the energy balance, the kinetic-to-internal ratio
     * over the steady window (the quasi-static acceptance), the contact
     * duty and the mass scaling.
     */
    template <int dim>
    class ExplicitSimulator : private solver::RunFrame
    {
    public:
      /** Set up for @p parameters on @p comm (files only if asked). */
      ExplicitSimulator(const RunParameters &parameters,
                        const MPI_Comm       comm,
                        const bool           write_files = true);

      /** Run all cycles and return the results. Throws Instability. */
      solver::RunResult
      run();

    private:
      /** Run the path on the mesh of refinement cycle @p cycle. */
      void
      run_cycle(const unsigned int cycle, solver::RunResult &result);

      /**
       * Open the forces, energy, visualization and particle files of
       * cycle @p cycle of @p c (those the run writes).
       */
      void
      open_files(const ExplicitCycle<dim> &c, const unsigned int cycle);

      /** Advance to the end of the motion, recording on the way. */
      void
      advance(ExplicitCycle<dim> &c, solver::RunResult &result);

      /** Erode failed cells and update the integrator (every N steps). */
      void
      erode(ExplicitCycle<dim> &c);

      /** Record the interval just finished. */
      void
      record(ExplicitCycle<dim> &c, solver::RunResult &result);

      /** Write visualization output for the latest record. */
      void
      visualize(ExplicitCycle<dim> &c, const unsigned int record_number);

      std::vector<ExplicitRecord>                      records;
      std::unique_ptr<postprocess::ForcesFile>         forces_file;
      std::unique_ptr<EnergyFile>                      energy_file;
      std::unique_ptr<postprocess::Visualization<dim>> visualization;
      /** The crushed particles' files (with the visualization's). */
      std::unique_ptr<postprocess::ParticleOutput<dim>> particle_output;
    };

    /** Run @p parameters with explicit dynamics in their dimension. */
    solver::RunResult
    run_explicit(const RunParameters &parameters,
                 const MPI_Comm       comm,
                 const bool           write_files = true);
  } // namespace explicit_dynamics
} // namespace rockcut

#endif
