// Parameters of the explicit dynamics engine (subsection "Solver/Explicit").
#ifndef rockcut_explicit_explicit_parameters_h
#define rockcut_explicit_explicit_parameters_h

#include <deal.II/base/parameter_handler.h>

namespace rockcut
{
  /**
   * The explicit dynamics engine of 'Solver/Time integration = explicit'
   * (doc/explicit.md). The namespace is not called 'explicit', a C++
   * keyword.
   */
  namespace explicit_dynamics
  {
    using namespace dealii;

    /** Parameters of subsection "Solver/Explicit". */
    struct ExplicitParameters
    {
      /**
       * The time step is this fraction of the stable limit (the smallest
       * element limit 2/omega_e, reduced for bulk viscosity and penalty
       * contact). Values above 1 are accepted by this struct (tests of the
       * limit) but not by the parameter file.
       */
      double safety_factor = 0.9;
      /**
       * Target time step of the selective mass scaling in s: cells whose
       * stable step is below it get their density raised until it is
       * reached (0: no mass scaling).
       */
      double target_time_step = 0;
      /**
       * Target time step of the mass scaling as a multiple of the mesh's
       * stable step at the start (safety and step factors included;
       * dimensionless, 0: 'target_time_step' instead). The smallest cells
       * then get the density factor f^2 at every refinement.
       */
      double target_time_step_factor = 0;
      /** Duration of the smooth start and stop of the obstacle, s. */
      double ramp_time = 5e-4;
      /** Linear bulk viscosity coefficient (LS-DYNA's Q2). */
      double linear_viscosity = 0.06;
      /** Quadratic bulk viscosity coefficient (LS-DYNA's Q1). */
      double quadratic_viscosity = 1.5;
      /** Mass-proportional damping coefficient alpha in 1/s. */
      double mass_damping = 0;
      /**
       * Coefficient beta of the local non-viscous damping (Cundall; FLAC,
       * PFC): each dof feels -beta |F| sign(v), F its net force. It damps
       * accelerations, not steady motion. Dimensionless, 0 to 1.
       */
      double local_damping = 0;
      /**
       * Time constant tau of the running mean vbar of each dof's velocity,
       * s (above 0).
       */
      double local_damping_time = 2e-5;
      /**
       * Whether the local damping acts on the fluctuation v - vbar,
       * -beta |F| sign(v - vbar), instead of on v: it then takes the energy
       * of the oscillations about a motion that changes slowly against tau
       * and does not drag that motion.
       */
      bool damp_fluctuation = false;
      /**
       * Penalty stiffness of a contact node as a fraction kappa of
       * m/dt^2 (m its lumped mass, dt the time step).
       */
      double contact_stiffness = 1;
      /**
       * Whether the obstacle's corners press on the rock's nearest exposed
       * face (CornerContact; 2D Q1 runs against a cutter with corners).
       */
      bool corner_contact = true;
      /**
       * Whether the cells that fail by a crack or by the mesh controls
       * leave their mass behind as rigid discs of crushed rock
       * (CrushedParticles; 2D Q1 runs against a cutter).
       */
      bool crushed_particles = false;
      /**
       * The normal dashpot of the crushed particles' contacts as a fraction
       * of its critical value. Dimensionless, 0 to 1.
       */
      double particle_damping_ratio = 0.3;
      /**
       * The crushed particles' spring stiffness as a fraction of m/dt^2
       * (twice that against the cutter). Dimensionless.
       */
      double particle_stiffness = 0.125;
      /**
       * The height above the original surface (y = 0) above which a crushed
       * particle leaves as debris, m.
       */
      double particle_escape_height = 0;
      /**
       * Whether the mud pressure presses the crushed particles together
       * and onto the rock and the cutter (CrushedParticles' seals).
       */
      bool particle_mud_pressure = false;
      /**
       * A crushed particle's area as a fraction of its cell's current area
       * (0: the largest disc inside the cell). Dimensionless, 0 to 1.
       */
      double particle_area_fraction = 0;

      /**
       * The square of the stable step's factor for contact and local
       * damping, 1/(1 + beta) - f kappa/4, with @p springs = f the penalty
       * springs a node may carry in units of a node spring: 0 without
       * contact, 1 with node springs, 1.5 with the corner springs too, 0.5
       * more with the crushed particles (doc/explicit.md).
       */
      double
      step_factor_squared(const double springs) const
      {
        return 1 / (1 + local_damping) - springs * contact_stiffness / 4;
      }
      /**
       * Duration over which an eroded cell's force is released, s (0: at
       * once); its mass goes when the release ends.
       */
      double release_time = 0;
      /** Time steps between two force records (and energy rows). */
      unsigned int output_interval = 50;
      /** Time steps between two failure checks (erosion). */
      unsigned int erosion_interval = 10;
      /**
       * The run stops when the time step falls below this fraction of the
       * first one (a collapsing cell).
       */
      double minimum_time_step_fraction = 1e-3;
      /**
       * The mean-dilatation (B-bar) treatment of Q1 cells, copied from
       * 'Discretization/Mean dilatation' so that both solvers discretise
       * the same way.
       */
      bool mean_dilatation = false;

      /** Declare the entries of subsection "Solver/Explicit". */
      static void
      declare(ParameterHandler &prm);
      /** Read the entries of subsection "Solver/Explicit". */
      void
      parse(ParameterHandler &prm);
    };
  } // namespace explicit_dynamics
} // namespace rockcut

#endif
