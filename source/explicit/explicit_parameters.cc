#include <rockcut/explicit/explicit_parameters.h>
#include <rockcut/parameters/declare_entry.h>
#include <rockcut/parameters/input_error.h>
#include <rockcut/parameters/units.h>

namespace rockcut
{
  namespace explicit_dynamics
  {
    using units::Quantity;
    using units::QuantityPattern;

    namespace
    {
      /** Declare the entries of the time step and the mass scaling. */
      void
      declare_time_step(ParameterHandler &prm)
      {
        declare_entry(
          prm,
          "Time step safety factor",
          "0.9",
          QuantityPattern(Quantity::dimensionless, 0, 1, true),
          "The time step is this fraction of the stable limit: the smallest "
          "element limit 2/omega_e (omega_e the largest eigenfrequency of a "
          "cell with its lumped mass and elastic stiffness on its current "
          "shape), reduced for the bulk viscosity and the penalty contact "
          "(doc/explicit.md). Dimensionless.");
        declare_entry(
          prm,
          "Target time step",
          "0 s",
          QuantityPattern(Quantity::time, 0, 1),
          "Selective mass scaling: every cell whose stable step (times the "
          "safety factor) is below this value gets its density raised until "
          "it reaches it; the added mass is reported in % of the total and "
          "where. 0 switches mass scaling off (or leaves it to 'Target time "
          "step factor'). Unit: time (s, ms, us; a bare number is s).");
        declare_entry(
          prm,
          "Target time step factor",
          "0",
          QuantityPattern(Quantity::dimensionless, 0, 1e4),
          "Selective mass scaling with its target given as this multiple "
          "of the mesh's stable time step at the start (the smallest "
          "cell's limit times the safety and step factors): the smallest "
          "cells then get their density raised by the square of it at every "
          "refinement, so that the added inertia does not grow as the mesh "
          "is refined, as it does with a fixed 'Target time step'. 0: off. "
          "Only one of the two may be set. Dimensionless.");
        declare_entry(
          prm,
          "Minimum time step fraction",
          "1e-3",
          QuantityPattern(Quantity::dimensionless, 0, 1, true),
          "The run stops with an error when the time step falls below this "
          "fraction of the first step (a cell collapsing). Dimensionless.");
      }

      /** Declare the entries of the damping, the contact and the output. */
      void
      declare_damping_and_output(ParameterHandler &prm)
      {
        declare_entry(prm,
                      "Linear bulk viscosity",
                      "0.06",
                      QuantityPattern(Quantity::dimensionless, 0, 10),
                      "Coefficient Q_l of the bulk viscosity q = rho l (Q_q "
                      "l d^2 - Q_l c d) for a volumetric strain rate d < 0 "
                      "(LS-DYNA's Q2, default 0.06). Dimensionless.");
        declare_entry(prm,
                      "Quadratic bulk viscosity",
                      "1.5",
                      QuantityPattern(Quantity::dimensionless, 0, 10),
                      "Coefficient Q_q of the bulk viscosity (LS-DYNA's Q1, "
                      "default 1.5). Dimensionless.");
        declare_entry(prm,
                      "Mass damping",
                      "0 1/s",
                      QuantityPattern(Quantity::rate, 0, 1e9),
                      "Mass-proportional damping: every node feels the force "
                      "-alpha m v. 0 switches it off. Unit: rate (1/s; a bare "
                      "number is 1/s).");
        declare_entry(
          prm,
          "Local damping",
          "0",
          QuantityPattern(Quantity::dimensionless, 0, 1, false, true),
          "Local non-viscous damping (Cundall 1987, the damping of FLAC and "
          "PFC): every dof feels -beta |F| sign(v), F its net force and v its "
          "velocity. It removes the energy of oscillations and stress waves "
          "but exerts no drag on a steady motion, where F vanishes, so a "
          "quasi-static process is not slowed. Its work is reported with the "
          "damping energy. 0 switches it off. Dimensionless, below 1.");
        declare_entry(
          prm,
          "Local damping velocity",
          "absolute",
          Patterns::Selection("absolute|fluctuation"),
          "The velocity whose sign the local damping opposes. 'absolute': v, "
          "-beta |F| sign(v) (FLAC's and PFC's local damping). "
          "'fluctuation': v - vbar, vbar a running mean of the dof's velocity "
          "over 'Local damping time'. A node carried along by the cutter "
          "while it rattles in contact then loses the energy of the rattle "
          "but is not dragged, which sign(v) does wherever |F| does not "
          "vanish on the motion. Experimental: where a dof moves slower "
          "than its mean the force pushes it on, so it can put energy in; "
          "a perfectly plastic sharp cut went unstable with it "
          "(doc/explicit.md). No unit.");
        declare_entry(
          prm,
          "Local damping time",
          "20 us",
          QuantityPattern(Quantity::time, 0, 1, true),
          "Time constant tau of the running mean vbar of every dof's velocity "
          "(dvbar/dt = (v - vbar)/tau), for 'fluctuation' and for the split of "
          "the damping work into the part done on vbar (summary.json "
          "damping_drift_energy_J, the drag on the slow motion). It must be "
          "long against the periods to be damped and short against the time "
          "over which the cut's motion changes. Unit: time.");
        declare_entry(
          prm,
          "Contact stiffness factor",
          "1",
          QuantityPattern(Quantity::dimensionless, 0, 2, true),
          "Penalty stiffness of a contact node as the fraction kappa of m/dt^2 "
          "(m its lumped, mass-scaled mass, dt the time step); the time step "
          "is reduced by sqrt(1/(1 + beta) - kappa/4), beta the local damping, "
          "to stay stable (doc/explicit.md). "
          "Dimensionless.");
        declare_entry(
          prm,
          "Corner contact",
          "true",
          Patterns::Bool(),
          "Let the obstacle's corners (the apexes of the cutter's rounded "
          "edges) press on the rock's nearest exposed face, as a second "
          "contact pass of penalty springs of half the node stiffness; "
          "node-to-surface contact alone lets a corner through a face "
          "between two nodes. A spring that starts inside the rock (on "
          "faces a removal has just exposed) starts unstretched, and its "
          "stiffness only falls within a contact (doc/explicit.md). 2D runs "
          "with polynomial degree 1 only; with it the time step is reduced "
          "by sqrt(1/(1 + beta) - 1.5 kappa/4). false: the corners' depth in "
          "the rock is still measured and reported. No unit.");
        declare_entry(
          prm,
          "Crushed particles",
          "false",
          Patterns::Bool(),
          "Keep the mass of every cell that fails by an open crack or by the "
          "mesh controls as a rigid disc of crushed rock at its centroid, with "
          "its velocity and the largest radius inside the cell; the discs "
          "press on the cutter, on the rock's exposed faces and on each "
          "other (penalty springs of a quarter of the node stiffness, a "
          "normal dashpot, Coulomb friction: the cutter's coefficient against "
          "the cutter, tan of the rock's residual friction angle otherwise), "
          "and leave when nothing lies within their radius. Cells of loose "
          "fragments leave as before. 2D runs with polynomial degree 1 only; "
          "the time step is reduced by a further half node spring "
          "(doc/explicit.md). No unit.");
        declare_entry(
          prm,
          "Particle damping ratio",
          "0.3",
          QuantityPattern(Quantity::dimensionless, 0, 1),
          "The normal dashpot of the crushed particles' contacts as a "
          "fraction of its critical value 2 sqrt(k m): the energy a grain "
          "collision loses (0.3: a restitution of about 0.37). "
          "Dimensionless.");
        declare_entry(
          prm,
          "Particle stiffness factor",
          "0.125",
          QuantityPattern(Quantity::dimensionless, 0, 0.25, true),
          "The crushed particles' contact springs as the fraction f of m/dt^2 "
          "(m the smaller mass of the pair, dt the mass-scaling target step; "
          "2 f against the cutter). A disc with n contacts has omega dt <= "
          "sqrt(n f); with 1/8 that stays below the dashpot's stability limit "
          "up to 17 contacts. Dimensionless.");
        declare_entry(
          prm,
          "Particle escape height",
          "0 mm",
          QuantityPattern(Quantity::length, -1, 1),
          "A crushed particle whose centre rises above this height over the "
          "original rock surface (y = 0) leaves as debris: in plane strain it "
          "has no side to leave by and would pile up on the cutter without "
          "bound, where in a real cut it flows round the cutter and away "
          "with the mud. Unit: length.");
        declare_entry(
          prm,
          "Particle area fraction",
          "0",
          QuantityPattern(Quantity::dimensionless, 0, 1),
          "A crushed particle's area as a fraction of the current area of "
          "the cell it is made of, so that the crushed layer keeps its volume "
          "as a packing of that density; its contacts then start unloaded at "
          "the overlaps they have and load only beyond them (doc/explicit.md, "
          "\"Crushed particles\"). 0: the largest disc about the centroid "
          "inside the cell and clear of the cutter, which starts without "
          "overlap and keeps only part of the cell's area. Dimensionless.");
        declare_entry(
          prm,
          "Particle mud pressure",
          "false",
          Patterns::Bool(),
          "Take the crushed layer as sealed against the mud (a layer of low "
          "permeability over the time of a cut): each contact of a crushed "
          "particle carries the confining pressure over a width (the disc's "
          "diameter against the rock and the cutter, 2 r/sqrt(3) between "
          "discs), as an attraction that its spring balances at rest, so "
          "that the layer's grains carry the mud pressure as an effective "
          "stress and their friction holds it (doc/explicit.md, \"Crushed "
          "particles\"). false: the particles carry no pressure. No unit.");
        declare_entry(prm,
                      "Ramp time",
                      "0.5 ms",
                      QuantityPattern(Quantity::time, 0, 1e3),
                      "The obstacle starts and stops each phase of its path "
                      "(indentation, cut) with a smooth speed ramp of this "
                      "duration; without geostatic initial stress the "
                      "confining pressure is ramped up over it first. Unit: "
                      "time.");
        declare_entry(
          prm,
          "Release time",
          "0 s",
          QuantityPattern(Quantity::time, 0, 1),
          "An eroded cell's force is released over this time with the smooth "
          "ramp (its stress, still from the rock law, is scaled from 1 to 0) "
          "instead of at once; its mass goes when the release ends. The "
          "exposed faces carry the pressure and the contact from the removal "
          "on. 0: at once. Unit: time.");
        declare_entry(prm,
                      "Output interval",
                      "50",
                      Patterns::Integer(1, 1000000000),
                      "Time steps between two rows of forces.csv and "
                      "energy.csv; the forces of a row are the means over "
                      "its interval. 'Output/Visualization interval' counts "
                      "these rows. No unit.");
        declare_entry(prm,
                      "Erosion interval",
                      "10",
                      Patterns::Integer(1, 1000000000),
                      "Time steps between two failure checks of the cells "
                      "(Erosion); the mass, the contact candidates and the "
                      "pressure faces are rebuilt after a removal. No unit.");
      }
    } // namespace

    void
    ExplicitParameters::declare(ParameterHandler &prm)
    {
      prm.enter_subsection("Solver");
      prm.enter_subsection("Explicit");
      declare_time_step(prm);
      declare_damping_and_output(prm);
      prm.leave_subsection();
      prm.leave_subsection();
    }

    void
    ExplicitParameters::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Solver");
      prm.enter_subsection("Explicit");
      const auto number = [&](const char *name, const Quantity quantity) {
        return units::parse_quantity(prm.get(name), quantity);
      };
      safety_factor =
        number("Time step safety factor", Quantity::dimensionless);
      target_time_step = number("Target time step", Quantity::time);
      target_time_step_factor =
        number("Target time step factor", Quantity::dimensionless);
      if (target_time_step > 0 && target_time_step_factor > 0)
        throw InputError(
          "Solver/Explicit/Target time step factor: set either it or "
          "'Target time step', not both (one of them must be 0)");
      minimum_time_step_fraction =
        number("Minimum time step fraction", Quantity::dimensionless);
      linear_viscosity =
        number("Linear bulk viscosity", Quantity::dimensionless);
      quadratic_viscosity =
        number("Quadratic bulk viscosity", Quantity::dimensionless);
      mass_damping       = number("Mass damping", Quantity::rate);
      local_damping      = number("Local damping", Quantity::dimensionless);
      local_damping_time = number("Local damping time", Quantity::time);
      damp_fluctuation =
        prm.get("Local damping velocity") == std::string("fluctuation");
      contact_stiffness =
        number("Contact stiffness factor", Quantity::dimensionless);
      corner_contact    = prm.get_bool("Corner contact");
      crushed_particles = prm.get_bool("Crushed particles");
      particle_damping_ratio =
        number("Particle damping ratio", Quantity::dimensionless);
      particle_escape_height =
        number("Particle escape height", Quantity::length);
      particle_stiffness =
        number("Particle stiffness factor", Quantity::dimensionless);
      particle_mud_pressure = prm.get_bool("Particle mud pressure");
      particle_area_fraction =
        number("Particle area fraction", Quantity::dimensionless);
      ramp_time        = number("Ramp time", Quantity::time);
      release_time     = number("Release time", Quantity::time);
      output_interval  = prm.get_integer("Output interval");
      erosion_interval = prm.get_integer("Erosion interval");
      prm.leave_subsection();
      prm.leave_subsection();
    }
  } // namespace explicit_dynamics
} // namespace rockcut
