#include <rockcut/parameters/declare_entry.h>
#include <rockcut/parameters/units.h>
#include <rockcut/solver/solver_parameters.h>

namespace rockcut
{
  namespace solver
  {
    void
    DiscretizationParameters::declare(ParameterHandler &prm)
    {
      prm.enter_subsection("Discretization");
      declare_entry(prm,
                    "Polynomial degree",
                    "1",
                    Patterns::Integer(1, 4),
                    "Degree of the continuous Lagrange (Q_k) displacement "
                    "elements. Q2 avoids volumetric locking under "
                    "isochoric plastic flow. No unit.");
      declare_entry(prm,
                    "Mean dilatation",
                    "false",
                    Patterns::Bool(),
                    "Whether the volumetric strain at every quadrature "
                    "point is the cell's mean (the B-bar method of Hughes "
                    "1980), so that Q1 cells do not lock when the plastic "
                    "flow turns isochoric (crushed rock at its critical "
                    "state). No unit.");
      prm.leave_subsection();
    }

    void
    DiscretizationParameters::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Discretization");
      polynomial_degree = prm.get_integer("Polynomial degree");
      mean_dilatation   = prm.get_bool("Mean dilatation");
      prm.leave_subsection();
    }

    void
    LoadingParameters::declare(ParameterHandler &prm)
    {
      prm.enter_subsection("Loading");
      declare_entry(prm,
                    "Indentation steps",
                    "10",
                    Patterns::Integer(1, 100000),
                    "Number of equal load steps in which the obstacle is "
                    "pressed to its depth. No unit.");
      declare_entry(prm,
                    "Cut steps",
                    "10",
                    Patterns::Integer(0, 100000),
                    "Number of equal load steps of the horizontal cut "
                    "after the indentation. No unit.");
      declare_entry(
        prm,
        "Cutter speed",
        "0.25 m/s",
        units::QuantityPattern(units::Quantity::velocity, 1e-9, 1e3),
        "Speed of the obstacle along its path (indentation and cut). In a "
        "quasi-static run the speed only turns load steps into time "
        "increments for rate effects ('Material/Viscosity/Relaxation time', "
        "'Material/Damage/Viscosity'); in an explicit run ('Solver/Time "
        "integration = explicit') the obstacle moves at this speed, reached "
        "and left with the smooth ramp of 'Solver/Explicit/Speed ramp "
        "time'. Unit: velocity (m/s, mm/s, ...; a bare number is m/s).");
      prm.leave_subsection();
    }

    void
    LoadingParameters::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Loading");
      indentation_steps = prm.get_integer("Indentation steps");
      cut_steps         = prm.get_integer("Cut steps");
      cutter_speed      = units::parse_quantity(prm.get("Cutter speed"),
                                           units::Quantity::velocity);
      prm.leave_subsection();
    }

    void
    SolverParameters::declare(ParameterHandler &prm)
    {
      prm.enter_subsection("Solver");
      declare_entry(
        prm,
        "Time integration",
        "quasi-static",
        Patterns::Selection("quasi-static|explicit"),
        "How a cutting run is advanced: 'quasi-static' (load steps solved "
        "by Newton's method with the contact active set) or 'explicit' "
        "(explicit dynamics: central differences with a lumped mass, "
        "penalty contact and the obstacle moving at 'Loading/Cutter "
        "speed'; its entries are in subsection 'Solver/Explicit', see "
        "doc/explicit.md).");
      declare_entry(prm,
                    "Maximum Newton iterations",
                    "30",
                    Patterns::Integer(1, 1000),
                    "Newton iterations allowed per load step before the "
                    "increment is halved. No unit.");
      declare_entry(prm,
                    "Relative tolerance",
                    "1e-6",
                    Patterns::Double(1e-16, 1e-1),
                    "Newton converges when the norm of the free residual "
                    "falls below this times the force scale (the norm of "
                    "the reactions and contact forces), the active set "
                    "is unchanged and the gaps are closed. "
                    "Dimensionless.");
      declare_entry(prm,
                    "Absolute tolerance",
                    "1e-12",
                    Patterns::Double(0, 1e6),
                    "Newton also converges when the free residual norm is "
                    "below this value. Unit: N in 3D, N/m in 2D (no "
                    "suffix).");
      declare_entry(prm,
                    "Line search steps",
                    "5",
                    Patterns::Integer(0, 30),
                    "Largest number of halvings of the Newton step in the "
                    "backtracking line search. No unit.");
      declare_entry(prm,
                    "Maximum cutbacks",
                    "5",
                    Patterns::Integer(0, 30),
                    "How often a load increment may be halved after "
                    "Newton fails before the run stops with an error. No "
                    "unit.");
      declare_entry(prm,
                    "Linear solver",
                    "GMRES",
                    Patterns::Selection("GMRES|CG|direct"),
                    "GMRES (any tangent), CG (only for a symmetric "
                    "tangent: associated flow) with an AMG preconditioner "
                    "built on the rigid-body modes, or a direct solver "
                    "(Trilinos Amesos, see 'Direct solver package').");
      declare_entry(prm,
                    "Direct solver package",
                    "KLU",
                    Patterns::Selection("KLU|MUMPS"),
                    "Sparse direct solver of 'Linear solver = direct', both "
                    "through Trilinos Amesos: KLU (serial, gathers the "
                    "matrix on rank 0; fine in 2D) or MUMPS (parallel, "
                    "nested-dissection ordering; much faster for 3D "
                    "systems). No unit.");
      declare_entry(prm,
                    "Linear tolerance",
                    "1e-10",
                    Patterns::Double(1e-16, 1e-1),
                    "Relative residual reduction of the iterative linear "
                    "solver. Dimensionless.");
      declare_entry(prm,
                    "Maximum linear iterations",
                    "2000",
                    Patterns::Integer(1, 100000),
                    "Iteration limit of the iterative linear solver; "
                    "reaching it is a Newton failure. No unit.");
      declare_entry(prm,
                    "Reuse preconditioner",
                    "true",
                    Patterns::Bool(),
                    "Keep the AMG hierarchy across the Newton iterations "
                    "of a load step (rebuilt at every step and whenever "
                    "a solve becomes slow).");
      declare_entry(prm,
                    "Rebuild threshold",
                    "60",
                    Patterns::Integer(1, 100000),
                    "Rebuild the reused AMG when a linear solve needed "
                    "more iterations than this. No unit.");
      declare_entry(prm,
                    "Extrapolate",
                    "true",
                    Patterns::Bool(),
                    "Start the Newton iteration of a step from the last "
                    "converged displacement plus the last converged "
                    "increment, scaled to the new step length, instead "
                    "of the last converged displacement.");
      declare_entry(
        prm,
        "Apex stiffness",
        "1e-3",
        Patterns::Double(0, 1),
        "Fraction of the elastic stiffness added to the Newton tangent at "
        "points returned to the apex of the cone, whose exact tangent has "
        "little or no stiffness. It changes the Newton matrix, not the "
        "residual, so the converged solution is the same. Dimensionless.");
      prm.leave_subsection();
    }

    void
    SolverParameters::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Solver");
      time_integration       = prm.get("Time integration") == "explicit" ?
                                 TimeIntegration::explicit_dynamics :
                                 TimeIntegration::quasi_static;
      max_newton_iterations  = prm.get_integer("Maximum Newton iterations");
      relative_tolerance     = prm.get_double("Relative tolerance");
      absolute_tolerance     = prm.get_double("Absolute tolerance");
      line_search_steps      = prm.get_integer("Line search steps");
      max_cutbacks           = prm.get_integer("Maximum cutbacks");
      const std::string type = prm.get("Linear solver");
      linear_solver          = type == "GMRES" ? LinearSolverType::gmres :
                               type == "CG"    ? LinearSolverType::cg :
                                                 LinearSolverType::direct;
      direct_solver_package  = prm.get("Direct solver package") == "MUMPS" ?
                                 "Amesos_Mumps" :
                                 "Amesos_Klu";
      linear_tolerance       = prm.get_double("Linear tolerance");
      max_linear_iterations  = prm.get_integer("Maximum linear iterations");
      reuse_preconditioner   = prm.get_bool("Reuse preconditioner");
      rebuild_threshold      = prm.get_integer("Rebuild threshold");
      extrapolate            = prm.get_bool("Extrapolate");
      apex_stiffness         = prm.get_double("Apex stiffness");
      prm.leave_subsection();
    }
  } // namespace solver
} // namespace rockcut
