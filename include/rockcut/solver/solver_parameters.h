// Parameters of the discretization, the load stepping and the nonlinear and
// linear solvers.
#ifndef rockcut_solver_solver_parameters_h
#define rockcut_solver_solver_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <string>

namespace rockcut
{
  namespace solver
  {
    using namespace dealii;

    /** Parameters of subsection "Discretization". */
    struct DiscretizationParameters
    {
      /** Polynomial degree of the Lagrange displacement elements. */
      unsigned int polynomial_degree = 1;
      /** Whether the volumetric strain is each cell's mean (B-bar). */
      bool mean_dilatation = false;

      /** Declare the entries of subsection "Discretization". */
      static void
      declare(ParameterHandler &prm);
      /** Read the entries of subsection "Discretization". */
      void
      parse(ParameterHandler &prm);
    };

    /** Parameters of subsection "Loading". */
    struct LoadingParameters
    {
      /** Load steps of the indentation phase. */
      unsigned int indentation_steps = 10;
      /** Load steps of the cut phase. */
      unsigned int cut_steps = 10;
      /** Speed of the cutter along its path in m/s (sets the time step). */
      double cutter_speed = 0.25;

      /** Declare the entries of subsection "Loading". */
      static void
      declare(ParameterHandler &prm);
      /** Read the entries of subsection "Loading". */
      void
      parse(ParameterHandler &prm);
    };

    /** The linear solvers available for the Newton systems. */
    enum class LinearSolverType
    {
      gmres,
      cg,
      direct
    };

    /** How a cutting run advances in time. */
    enum class TimeIntegration
    {
      /** Load steps solved by Newton's method (solver::Simulator). */
      quasi_static,
      /** Explicit dynamics (the engine of include/rockcut/explicit/). */
      explicit_dynamics
    };

    /** Parameters of subsection "Solver". */
    struct SolverParameters
    {
      /** The time integration of a cutting run. */
      TimeIntegration time_integration = TimeIntegration::quasi_static;
      /** Newton iterations per load step before a cutback. */
      unsigned int max_newton_iterations = 30;
      /** Convergence: residual norm relative to the force scale. */
      double relative_tolerance = 1e-6;
      /** Convergence: absolute residual norm in N (3D) or N/m (2D). */
      double absolute_tolerance = 1e-12;
      /** Largest number of halvings in the line search. */
      unsigned int line_search_steps = 5;
      /** Largest number of halvings of a load increment. */
      unsigned int max_cutbacks = 5;
      /** Linear solver. */
      LinearSolverType linear_solver = LinearSolverType::gmres;
      /** Trilinos Amesos package of the direct solver. */
      std::string direct_solver_package = "Amesos_Klu";
      /** Relative tolerance of the iterative linear solver. */
      double linear_tolerance = 1e-10;
      /** Iteration limit of the iterative linear solver. */
      unsigned int max_linear_iterations = 2000;
      /** Whether to keep the AMG hierarchy across Newton iterations. */
      bool reuse_preconditioner = true;
      /** Rebuild the AMG when a solve took more iterations than this. */
      unsigned int rebuild_threshold = 60;
      /** Start each step from the extrapolated last increment. */
      bool extrapolate = true;
      /** Fraction of the elastic stiffness added to the apex tangent. */
      double apex_stiffness = 1e-3;

      /** Declare the entries of subsection "Solver". */
      static void
      declare(ParameterHandler &prm);
      /** Read the entries of subsection "Solver". */
      void
      parse(ParameterHandler &prm);
    };
  } // namespace solver
} // namespace rockcut

#endif
