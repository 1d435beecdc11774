// The explicit dynamics integrator: central differences (velocity Verlet)
// with a lumped mass over the spatial operator, the pressure and the
// penalty contact.
#ifndef rockcut_explicit_explicit_dynamics_h
#define rockcut_explicit_explicit_dynamics_h

#include <rockcut/explicit/corner_contact.h>
#include <rockcut/explicit/crushed_particles.h>
#include <rockcut/explicit/dof_layout.h>
#include <rockcut/explicit/energy_balance.h>
#include <rockcut/explicit/explicit_parameters.h>
#include <rockcut/explicit/internal_force.h>
#include <rockcut/explicit/lumped_mass.h>
#include <rockcut/explicit/obstacle_motion.h>
#include <rockcut/explicit/penalty_contact.h>
#include <rockcut/explicit/pressure_load.h>
#include <rockcut/solver/erosion.h>
#include <rockcut/solver/simulator.h>

#include <map>
#include <memory>
#include <vector>

namespace rockcut
{
  namespace explicit_dynamics
  {
    /**
     * Thrown when an explicit run becomes unstable (non-finite values, a
     * cell turned inside out) or its time step collapses; a NonConvergence,
     * so the program exits with code 2 and studies record the case as not
     * converged.
     */
    class Instability : public solver::NonConvergence
    {
    public:
      using solver::NonConvergence::NonConvergence;
    };

    /** The forces and contact over the steps since the last summary. */
    template <int dim>
    struct IntervalSummary
    {
      /** Steps in the interval. */
      unsigned int steps = 0;
      /**
       * Mean force of the obstacle on the rock over the interval (all
       * ranks; N/m in 2D).
       */
      Tensor<1, dim> mean_force;
      /**
       * Its split by cutter part (zero without set_cutter_parts(); all
       * ranks; N/m in 2D).
       */
      CutterPartForces<dim> mean_parts;
      /** Steps of the interval in which some node was in contact. */
      unsigned int contact_steps = 0;
      /** Nodes in contact at the last step. */
      unsigned int contact_nodes = 0;
      /** Of those, the nodes whose friction stayed inside the cone. */
      unsigned int stick_nodes = 0;
      /** Largest penetration in the interval, m. */
      double max_penetration = 0;
      /**
       * Deepest obstacle corner inside the rock in the interval, its
       * distance to the rock's surface, m (measured also with 'Corner
       * contact' off).
       */
      double corner_depth = 0;
      /** Steps of the interval with a corner inside a cell unseen. */
      unsigned int buried_corner_steps = 0;
      /** Crushed particles alive at the last step, and made so far. */
      unsigned int particles = 0, particles_created = 0;
      /**
       * The most face contacts of one rank in a step of the interval with
       * a particle's centre through the face (should stay 0).
       */
      unsigned int particles_through_faces = 0;
      /** CrushedParticles::area_fraction() at the last step. */
      double particles_area_fraction = 0;
      /**
       * The mean load parameter of the obstacle over the interval (where
       * the mean force acts; 0 without a motion).
       */
      double mean_load_parameter = 0;
    };

    /**
     * The explicit integrator (Belytschko, Liu & Moran, box 6.1): with the
     * lumped mass M and the net force F^n = f_ext - f_int + f_contact at
     * u^n,
     *   v^(n+1/2) = v^(n-1/2) + dt^n M^-1 (F^n - beta |F^n| sgn v^(n-1/2)
     *                                      - alpha M v^(n-1/2)),
     *   u^(n+1)   = u^n + dt^(n+1/2) v^(n+1/2),
     * with dt^n the mean of the two half steps, supported and massless
     * dofs held at rest, then the forces at u^(n+1): the stress update and
     * internal forces (InternalForceOperator), the confining pressure on
     * the current exposed faces (PressureLoad) and the penalty contact
     * against the obstacle at its prescribed position (PenaltyContact).
     * With 'Corner contact' the obstacle's corners press on the nearest
     * exposed face (CornerContact). The next step is the safety factor times
     * the smallest cell limit (times sqrt(1/(1 + beta) - kappa/4) for contact
     * and local damping; kappa = 0 without contact, 1.5 times the node
     * contact's with the corner springs), or the target step of the
     * mass scaling if that is smaller. The velocity is exchanged between
     * ranks once per step; the displacement's ghosts follow from it.
     */
    template <int dim>
    class ExplicitDynamics
    {
    public:
      /**
       * The dynamics of @p model under @p law with @p density (kg/m^3)
       * from rest at the initial stress. @p obstacle and @p motion may be null
       * (no contact); the confining @p pressure acts on @p pressure_boundaries
       * (and the faces erosion exposes); contact acts on @p contact_boundaries
       * inside @p search_box with friction coefficient @p mu.
       */
      ExplicitDynamics(solver::FEModel<dim>               &model,
                       const material::RockLaw            &law,
                       const double                        density,
                       const ExplicitParameters           &parameters,
                       const SymmetricTensor<2, 3>        &initial_stress,
                       const double                        pressure,
                       const std::set<types::boundary_id> &pressure_boundaries,
                       geometry::Obstacle<dim>            *obstacle,
                       const ObstacleMotion<dim>          *motion,
                       const std::set<types::boundary_id> &contact_boundaries,
                       const BoundingBox<dim>             &search_box,
                       const double                        mu);

      /**
       * Mass scaling, the mass, and the forces of the initial state; call
       * once before the first step (after setting initial velocities).
       */
      void
      initialize();

      /** Advance one time step. Throws Instability. */
      void
      step();

      /**
       * After Erosion removed cells: book their elastic energy as removed,
       * start releasing their forces (InternalForceOperator::
       * begin_release), update the mass (update_mass(), which books the
       * kinetic energy of the mass removed), rebuild the pressure faces and
       * the contact candidates, and recompute the forces.
       */
      void
      update_after_removal();

      /**
       * Remove the mass of cells whose release has ended and raise the
       * mass scaling where cells fell below the target step (called every
       * 'Erosion interval' steps).
       */
      void
      update_mass();

      /** Raise the mass scaling where cells fell below the target step. */
      void
      update_mass_scaling();

      /** The forces and contact since the last call (all ranks). */
      IntervalSummary<dim>
      interval_summary();

      /** The energies so far (all ranks; per unit width in 2D). */
      EnergyBalance
      energies() const;

      /** The current time, s. */
      double
      time() const
      {
        return current_time;
      }

      /** The next time step, s. */
      double
      time_step() const
      {
        return next_step;
      }

      /** The smallest stable cell step at the last force evaluation, s. */
      double
      stable_time_step() const
      {
        return stable_step;
      }

      /** Time steps taken. */
      unsigned int
      n_steps() const
      {
        return steps;
      }

      /** The displacement (ghosted). */
      const VectorType &
      displacement() const
      {
        return u;
      }

      /**
       * The velocity v^(n-1/2) (ghosted); its owned entries may be set
       * before initialize() (the velocity at t = 0).
       */
      VectorType &
      velocity()
      {
        return v;
      }

      /** The velocity v^(n-1/2) (ghosted). */
      const VectorType &
      velocity() const
      {
        return v;
      }

      /** The nodal masses (owned and ghost entries). */
      const VectorType &
      nodal_mass() const
      {
        return mass;
      }

      /** The layout of the vectors. */
      const DofLayout<dim> &
      dof_layout() const
      {
        return layout;
      }

      /** Where mass scaling added mass, and its target step. */
      MassScalingReport
      mass_scaling() const
      {
        MassScalingReport report = lumped_mass.report(model);
        report.target_time_step  = target_step;
        return report;
      }

      /** The crushed particles (null unless enabled). */
      const CrushedParticles<dim> *
      crushed_particles() const
      {
        return particles.get();
      }

      /** The obstacle's velocity over the last step, m/s. */
      const Tensor<1, dim> &
      cutter_velocity() const
      {
        return obstacle_velocity;
      }

      /** The penalty contact (null without an obstacle). */
      const PenaltyContact<dim> *
      contact() const
      {
        return penalty.get();
      }

      /**
       * The shape of the locally owned @p cell for the erosion's mesh
       * controls: its smallest det F and its time step ratio (current over
       * reference shape) at the last stress update.
       */
      solver::CellShape
      cell_shape(
        const typename Triangulation<dim>::active_cell_iterator &cell) const;

      /** Statistics of the last stress update (this rank). */
      const OperatorTotals &
      last_update() const
      {
        return last_totals;
      }

      /**
       * Let the contact friction act on the total normal stress, the
       * penalty force plus the confining pressure's nodal force along the
       * contact normal ('Contact/Friction on total normal stress').
       */
      void
      set_friction_on_total_normal_stress(const bool enabled)
      {
        total_normal_friction = enabled;
      }

      /**
       * Keep the mass of failed cells as crushed particles with the contact
       * values @p contact, against the faces of the surface @p boundaries
       * near @p search_box (call before initialize(); needs an obstacle,
       * 2D and Q1).
       */
      void
      enable_crushed_particles(const ParticleContactParameters    &contact,
                               const std::set<types::boundary_id> &boundaries,
                               const BoundingBox<dim>             &search_box);

      /**
       * Split the obstacle's force by the parts of the cutter @p sorter
       * tells (IntervalSummary::mean_parts).
       */
      void
      set_cutter_parts(const CutterPartSorter<dim> &sorter);

      /** The cutter's part sorter (null without set_cutter_parts()). */
      const CutterPartSorter<dim> *
      cutter_parts() const
      {
        return part_sorter.get();
      }

      /** Override the time step of the next steps (0: computed). */
      void
      set_fixed_time_step(const double dt)
      {
        fixed_step = dt;
      }

    private:
      /**
       * The smallest limit of this rank's surviving cells, s, with their
       * mass scaling if @p scaled (the largest double without any).
       */
      double
      smallest_cell_time_step(const bool scaled) const;

      /**
       * The net force of owned dof @p i (with mass) at the integer step,
       * damping included: F - beta |F| sign(w) - alpha m v, with v =
       * @p v_old the velocity of the half step before and w = v - v_ref
       * (v_ref the dof's running mean for 'fluctuation', else 0); sign(w)
       * is linear where |w| is below the change dt_mean |F|/m of one step.
       */
      double
      net_force(const unsigned int i,
                const double       v_old,
                const double       dt_mean) const;

      /**
       * The velocity update v += dt_mean M^-1 F_net, with the damping work
       * of the step and its part on the running mean, which follows v.
       */
      void
      update_velocity(const double dt_mean);

      /**
       * The factor of the stable step for penalty contact and local
       * damping, sqrt(1/(1 + beta) - kappa/4) (kappa = 0 without contact;
       * 1.5 kappa with the corner contact's springs).
       */
      double
      step_factor() const;

      /** Forces at the current state; with @p update the stresses too. */
      void
      evaluate_forces(const bool update, const Tensor<1, dim> &motion);

      /**
       * The particles' forces at the current state (into force, their
       * dissipative part into particle_dissipative, compressed); with
       * @p update the step just taken adds its slip to the stick springs.
       */
      void
      apply_particles(const bool update);

      /**
       * The step that sets the corner and particle springs' stiffness, s:
       * the mass scaling's target, else the last step.
       */
      double
      spring_time_step() const;

      /** The energy of this rank's penalty, corner and particle springs. */
      double
      spring_energy() const;

      /** Make particles of the cells eroded since known_eroded. */
      void
      create_particles();

      /** The next step from the cells' limits; throws if unstable. */
      void
      choose_next_step();

      solver::FEModel<dim>                &model;
      ExplicitParameters                   parameters;
      DofLayout<dim>                       layout;
      LumpedMass<dim>                      lumped_mass;
      InternalForceOperator<dim>           internal;
      PressureLoad<dim>                    pressure_load;
      std::unique_ptr<PenaltyContact<dim>> penalty;
      /** The obstacle's corners against the faces (2D Q1 only). */
      std::unique_ptr<CornerContact<dim>> corner;
      CornerTotals<dim>                   last_corner;
      /** The failed cells' mass as discs (null unless enabled). */
      std::unique_ptr<CrushedParticles<dim>> particles;
      /** The cutter's parts (null: no split), and the interval's sums. */
      std::unique_ptr<CutterPartSorter<dim>> part_sorter;
      CutterPartForces<dim>                  interval_parts;
      ParticleTotals<dim>                    last_particles;
      unsigned int                           interval_through = 0;
      /** The dissipative part of the particles' forces on the nodes. */
      VectorType particle_dissipative;
      /** The obstacle's velocity over the last step, m/s. */
      Tensor<1, dim>             obstacle_velocity;
      double                     interval_corner_depth = 0;
      unsigned int               interval_buried       = 0;
      geometry::Obstacle<dim>   *obstacle;
      const ObstacleMotion<dim> *motion;
      VectorType                 u, v, du, zero, force, mass, inverse_mass;
      /** The running mean of v over 'Local damping time' (owned dofs). */
      VectorType mean_velocity;
      /** The confining pressure's nodal forces (total-normal friction). */
      VectorType pressure_force;
      bool       total_normal_friction = false;
      double     current_time          = 0;
      double     last_step             = 0;
      double     next_step             = 0;
      double     first_step            = 0;
      /** The mass scaling's target step, s (0: none; set by initialize()). */
      double             target_step = 0;
      double             stable_step = 0;
      double             fixed_step  = 0;
      unsigned int       steps       = 0;
      Tensor<1, dim>     contact_force;
      OperatorTotals     last_totals;
      EnergyBalance      energy;
      ContactTotals<dim> last_contact;
      Tensor<1, dim>     interval_force;
      std::vector<char>  interval_contact;
      double             interval_penetration = 0;
      double             interval_load        = 0;
      /** The eroded flags the mass and the surfaces were last built for. */
      std::vector<char> known_eroded;
      /** The layout's index of each owned cell, by active cell index. */
      std::map<unsigned int, unsigned int> cell_index;

      /**
       * Reassemble the mass; returns half the sum over the owned dofs of
       * the mass change times the squared velocity (J).
       */
      double
      reassemble_mass();
    };
  } // namespace explicit_dynamics
} // namespace rockcut

#endif
