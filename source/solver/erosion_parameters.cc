#include <rockcut/parameters/declare_entry.h>
#include <rockcut/solver/erosion_parameters.h>

namespace rockcut
{
  namespace solver
  {
    void
    ErosionParameters::declare(ParameterHandler &prm)
    {
      prm.enter_subsection("Erosion");
      declare_entry(prm,
                    "Enable erosion",
                    "false",
                    Patterns::Bool(),
                    "Whether failed cells are removed (element erosion). A "
                    "cell fails by what frees material, never by "
                    "compressive damage: an open tensile crack (the tensile "
                    "damage at 'Material/Damage/Maximum damage' with the "
                    "major principal effective stress >= 0), a loose "
                    "fragment, or the distortion limit. A removed cell stays "
                    "in the mesh without stiffness, load or mass; the faces "
                    "it exposes become contact candidates and carry the "
                    "confining pressure where the mud reaches them ('Chip "
                    "hold-down'). No unit.");
      declare_entry(prm,
                    "Failure criterion",
                    "any point",
                    Patterns::Selection("any point|all points"),
                    "A cell fails when one of its integration points fails "
                    "(open crack or distortion limit) or when all of them "
                    "do (as ABAQUS' element deletion offers). No unit.");
      declare_entry(prm,
                    "Distortion limit",
                    "0",
                    Patterns::Double(0, 1e3),
                    "A cell is removed when the equivalent plastic strain at "
                    "an integration point reaches this value: a mesh "
                    "control for cells too distorted to compute (explicit "
                    "codes use 0.5-2), not a material failure; crushed rock "
                    "below it stays and carries load. Such removals are "
                    "counted apart in forces.csv and summary.json. 0: not "
                    "used. Dimensionless.");
      declare_entry(prm,
                    "Distortion limit scaling",
                    "strain",
                    Patterns::Selection("strain|slip"),
                    "'strain': the distortion limit is the plastic strain at "
                    "every point; 'slip': it is the plastic strain of a band "
                    "of 'Material/Softening/Softening band width' L, so a "
                    "cell of size h reaches it at the limit times L/h, the "
                    "same slip across a band of one cell on any mesh (as "
                    "the crushing's crack band). Without a band width the "
                    "two are the same. No unit.");
      declare_entry(prm,
                    "Jacobian limit",
                    "0.2",
                    Patterns::Double(0, 1),
                    "Explicit runs: a cell is removed when det F, the ratio "
                    "of its current to its initial volume, falls below this "
                    "value at one of its integration points. Rock compresses "
                    "by a few per cent at most, so such a cell is folding "
                    "(a crushed or cracked cell flattened by the cutter "
                    "without reaching the distortion limit) and would turn "
                    "inside out and stop the run. A mesh control like the "
                    "distortion limit, counted with it, and applied in every "
                    "cell, not only in the erodible region. 0: not used. "
                    "Dimensionless.");
      declare_entry(prm,
                    "Time step limit",
                    "0",
                    Patterns::Double(0, 1),
                    "Explicit runs: a cell is removed when its stable time "
                    "step, computed from its current shape, falls below "
                    "this fraction of the one of its undeformed shape (as "
                    "LS-DYNA erodes solids whose time step falls below a "
                    "minimum). It measures the distortion that limits an "
                    "explicit run, shear as well as folding, whatever the "
                    "plastic strain that caused it. A mesh control like the "
                    "distortion limit, counted with it, and applied in every "
                    "cell, not only in the erodible region (mass scaling "
                    "would otherwise keep a collapsing cell computable by "
                    "adding mass without bound). 0: not used. "
                    "Dimensionless.");
      declare_entry(prm,
                    "Erodible region",
                    "groove band",
                    Patterns::Selection("groove band|everywhere"),
                    "Which cells may fail: those whose centre lies in the "
                    "groove band that the cutter sweeps (see 'Mesh "
                    "refinement'), as one defines an erodible element set in "
                    "ABAQUS, or every cell. Outside the band the rock still "
                    "damages but is not removed, which keeps stress "
                    "concentrations at the supports from eroding the base. "
                    "The Jacobian and time step limits apply everywhere. "
                    "No unit.");
      declare_entry(prm,
                    "Remove fragments",
                    "true",
                    Patterns::Bool(),
                    "Whether pieces of surviving cells that are no longer "
                    "connected through faces to the supported base are "
                    "removed too (each removal is logged). No unit.");
      declare_entry(prm,
                    "Sealed cracks stay",
                    "true",
                    Patterns::Bool(),
                    "If true an open crack removes its cell only where the "
                    "mud reaches it: the cell has a face on a boundary that "
                    "carries the confining pressure, or shares a face with "
                    "a vented eroded cell (see 'Chip hold-down'). A crack "
                    "sealed inside the rock stays as a damaged cell, which "
                    "carries compression across the crack and no tension. "
                    "The distortion limit and loose fragments are not "
                    "affected. If false every open crack removes its cell. "
                    "No unit.");
      declare_entry(prm,
                    "Maximum passes per step",
                    "4",
                    Patterns::Integer(0, 100),
                    "After cells fail, the step is solved again at the same "
                    "load, up to this many times, so that the failure can "
                    "spread before the load advances. No unit.");
      declare_entry(prm,
                    "Release ramp steps",
                    "0",
                    Patterns::Integer(0, 1000),
                    "When the solve at the same load after a removal fails, "
                    "release the removed cells' forces on the rock (and the "
                    "confining pressure's move onto the exposed faces) over "
                    "this many sub-steps instead, each starting from the "
                    "previous equilibrium, as ABAQUS ramps the forces of "
                    "removed elements down over a step. 0: no ramp; the "
                    "removal is left to the next load step, as before. No "
                    "unit.");
      prm.leave_subsection();
    }

    void
    ErosionParameters::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Erosion");
      enabled            = prm.get_bool("Enable erosion");
      criterion          = prm.get("Failure criterion") == "any point" ?
                             FailureCriterion::any_point :
                             FailureCriterion::all_points;
      distortion_limit   = prm.get_double("Distortion limit");
      distortion_as_slip = prm.get("Distortion limit scaling") == "slip";
      jacobian_limit     = prm.get_double("Jacobian limit");
      time_step_limit    = prm.get_double("Time step limit");
      remove_fragments   = prm.get_bool("Remove fragments");
      sealed_cracks_stay = prm.get_bool("Sealed cracks stay");
      groove_band_only   = prm.get("Erodible region") == "groove band";
      max_passes         = prm.get_integer("Maximum passes per step");
      release_ramp_steps = prm.get_integer("Release ramp steps");
      prm.leave_subsection();
    }
  } // namespace solver
} // namespace rockcut
