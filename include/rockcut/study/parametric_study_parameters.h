// Parameters of the parametric study, subsection "Parametric study".
#ifndef rockcut_study_parametric_study_parameters_h
#define rockcut_study_parametric_study_parameters_h

#include <deal.II/base/numbers.h>
#include <deal.II/base/parameter_handler.h>

#include <vector>

namespace rockcut
{
  namespace study
  {
    using namespace dealii;

    /**
     * How the lists of chamfers and back-rakes make geometries (every
     * geometry then runs at every confining pressure of the study).
     */
    enum class CaseList
    {
      /** Every chamfer with every back-rake. */
      product,
      /** The i-th chamfer with the i-th back-rake. */
      pairs
    };

    /** One case of a study. */
    struct StudyCase
    {
      /** Chamfer size in m (0: sharp). */
      double chamfer_size = 0;
      /** Back-rake angle in rad. */
      double back_rake_angle = 0;
      /** Groove refinement levels of the case. */
      unsigned int groove_levels = 0;
      /** Confining pressure of the case in Pa (compressive positive). */
      double confining_pressure = 0;
      /**
       * 'Solver/Explicit/Target time step factor' of the case (the
       * multiple of the mesh's stable step that the mass scaling targets;
       * 0: the base run's mass scaling as it is).
       */
      double mass_scaling_factor = 0;
    };

    /**
     * Parameters of subsection "Parametric study": the chamfer sizes,
     * back-rake angles and confining pressures to run, how they combine, and
     * how many MPI ranks each case gets.
     */
    struct ParametricStudyParameters
    {
      /** Chamfer sizes in m. */
      std::vector<double> chamfer_sizes = {0.016 * 0.0254};
      /** Back-rake angles in rad. */
      std::vector<double> back_rake_angles = {20 * M_PI / 180};
      /** How the lists of chamfers and back-rakes combine. */
      CaseList case_list = CaseList::product;
      /**
       * Confining pressures in Pa at which every geometry runs (empty: the
       * base run's 'Boundary conditions/Confining pressure' only).
       */
      std::vector<double> confining_pressures;
      /** Ranks per case (0: all ranks, cases one after another). */
      unsigned int ranks_per_case = 0;
      /**
       * Cuts per case on meshes shifted in depth (1: the base mesh only);
       * the case reports their mean and its standard error.
       */
      unsigned int mesh_placements = 1;
      /**
       * Groove refinement levels to run every geometry at (empty: the base
       * run's only); successive levels are compared for mesh objectivity.
       */
      std::vector<unsigned int> groove_levels;
      /**
       * Mass-scaling multiples ('Solver/Explicit/Target time step factor')
       * to run every geometry at, decreasing (empty: the base run's mass
       * scaling only); successive multiples are compared for convergence
       * in the mass scaling.
       */
      std::vector<double> mass_scaling_factors;
      /**
       * Whether a case at groove level L gets the base's cut steps times
       * 2^(L - base level), the same step per groove cell.
       */
      bool scale_cut_steps = true;
      /**
       * Largest change of the MSE between successive groove levels that
       * counts as mesh-objective, as a fraction (0.1: 10 %).
       */
      double objectivity_tolerance = 0.1;

      /**
       * The cases, in order: for each geometry (chamfer and back-rake) each
       * pressure, for each pressure each groove level, and for each level
       * each mass-scaling multiple, so that the levels (or the multiples) of
       * one geometry and pressure are in a row. Without a list of groove
       * levels every case has the base run's @p base_groove_levels, without
       * a list of pressures the base run's @p base_pressure (Pa), without a
       * list of multiples the base run's @p base_mass_scaling_factor.
       */
      std::vector<StudyCase>
      cases(const unsigned int base_groove_levels,
            const double       base_pressure,
            const double       base_mass_scaling_factor = 0) const;

      /** Declare the entries of subsection "Parametric study". */
      static void
      declare(ParameterHandler &prm);
      /** Read the entries of subsection "Parametric study". */
      void
      parse(ParameterHandler &prm);
    };
  } // namespace study
} // namespace rockcut

#endif
