// The run of 'Simulation type = parametric study'.
#ifndef rockcut_study_parametric_study_h
#define rockcut_study_parametric_study_h

#include <deal.II/base/mpi.h>

#include <rockcut/parameters/run_parameters.h>

#include <limits>
#include <string>
#include <vector>

namespace rockcut
{
  namespace study
  {
    /** The outcome of one case. */
    struct CaseResult
    {
      /** The case. */
      StudyCase configuration;
      /**
       * Steady-window metrics (see postprocess::SteadyWindow); with several
       * mesh placements their means.
       */
      double mse = 0, mse_nominal = 0, cutting_force = 0, normal_force = 0,
             aggressiveness = 0, force_angle_deg = 0;
      /**
       * Standard errors of the means of the MSE, Fc and Fn over the mesh
       * placements (0 with one placement).
       */
      double mse_error = 0, cutting_force_error = 0, normal_force_error = 0;
      /**
       * The local and mass damping's work over the cutter work of the
       * explicit run (its numerical dissipation; the mean over the
       * placements; NaN for a quasi-static run).
       */
      double damping_share = std::numeric_limits<double>::quiet_NaN();
      /** Number of mesh placements averaged. */
      unsigned int n_placements = 1;
      /** Degrees of freedom (the mean over the placements). */
      double n_dofs = 0;
      /** Wall time of the case in s (all its placements). */
      double wall_time = 0;
      /** "ok", "not converged" or "self-check failed". */
      std::string status = "ok";
    };

    /**
     * The parameters of one cutting run of a study: @p base with the case's
     * chamfer, back-rake, groove level and confining pressure (the geostatic
     * initial stress follows the pressure), its mass-scaling multiple if it
     * has one (in place of the base's target step), the cut steps scaled to the
     * level if 'Scale cut steps' is set, its output in @p directory
     * without screen output, and for placement @p k of @p n_placements > 1
     * a coarse mesh line k/N of a groove cell below the depth of cut.
     */
    RunParameters
    case_parameters(const RunParameters &base,
                    const StudyCase     &c,
                    const unsigned int   k,
                    const unsigned int   n_placements,
                    const std::string   &directory);

    /**
     * Run the cases of subsection "Parametric study": each is the cutting
     * run of @p parameters with its chamfer and back-rake, in
     * <output directory>/case_NN/ (case_NN_pK/ for its mesh placements,
     * whose results go to placements.csv). With 'Ranks per case' = N > 0 the
     * ranks of @p comm split into groups of N that run cases concurrently. Rank
     * 0 writes study.csv, window_samples.csv per case and the figures. Every
     * rank returns all results. With 'Groove refinement levels' listing two
     * or more levels, rank 0 also writes objectivity.csv (see
     * compare_levels()), with 'Mass scaling factors' listing two or more
     * multiples mass_scaling.csv (see compare_mass_scaling()).
     */
    std::vector<CaseResult>
    run_parametric_study(const RunParameters &parameters, const MPI_Comm comm);
  } // namespace study
} // namespace rockcut

#endif
