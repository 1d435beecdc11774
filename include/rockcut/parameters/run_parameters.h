// All parameters of a run, one struct per subsection, and the checks that
// involve more than one subsection.
#ifndef rockcut_parameters_run_parameters_h
#define rockcut_parameters_run_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <rockcut/calibration/calibration_parameters.h>
#include <rockcut/contact/contact_parameters.h>
#include <rockcut/discrepancy/discrepancy_parameters.h>
#include <rockcut/explicit/explicit_parameters.h>
#include <rockcut/geometry/obstacle_setup.h>
#include <rockcut/geometry/pdc_cutter.h>
#include <rockcut/geometry/rock_sample.h>
#include <rockcut/material/rock_material.h>
#include <rockcut/postprocess/output_parameters.h>
#include <rockcut/solver/boundary_conditions.h>
#include <rockcut/solver/erosion_parameters.h>
#include <rockcut/solver/solver_parameters.h>
#include <rockcut/solver/venting.h>
#include <rockcut/study/parametric_study_parameters.h>
#include <rockcut/triaxial/triaxial_parameters.h>

#include <string>

namespace rockcut
{
  /** What a run computes. */
  enum class SimulationType
  {
    /** Indentation and cutting of the rock sample (the FE solver). */
    cutting,
    /** Triaxial compression tests of the rock law. */
    triaxial,
    /** Fit of the rock law to triaxial data. */
    calibration,
    /** Cutting runs over a list of cutter geometries. */
    parametric_study,
    discrepancy,
    synthetic_data
  };

  /**
   * Everything a run needs, parsed from a parameter file. Each member owns
   * the entries of one subsection.
   */
  struct RunParameters
  {
    /** What the run computes. */
    SimulationType simulation_type = SimulationType::cutting;
    /** 2 (plane strain) or 3. */
    unsigned int dimension = 2;
    /** The parameter file this was read from (for original.prm). */
    std::string parameter_file;

    geometry::RockSampleParameters     sample;
    geometry::MeshRefinementParameters refinement;
    geometry::CutterParameters         cutter;
    geometry::ObstacleParameters       obstacle;
    material::MaterialParameters       material;
    solver::ErosionParameters          erosion;
    /** Entry "Chip hold-down" of subsection "Erosion". */
    solver::HoldDownParameters         hold_down;
    solver::BoundaryParameters         boundary;
    contact::ContactParameters         contact;
    solver::DiscretizationParameters   discretization;
    solver::LoadingParameters          loading;
    solver::SolverParameters           solver;
    /** Subsection "Solver/Explicit". */
    explicit_dynamics::ExplicitParameters explicit_solver;
    postprocess::OutputParameters         output;
    triaxial::TriaxialParameters          triaxial;
    calibration::CalibrationParameters    calibration;
    study::ParametricStudyParameters      study;
    /** Subsection "Discrepancy". */
    discrepancy::DiscrepancyParameters discrepancy;
    /** Subsection "Synthetic data". */
    discrepancy::SyntheticDataParameters synthetic;

    /** Declare every entry of every subsection. */
    static void
    declare(dealii::ParameterHandler &prm);

    /** Read every subsection, then run check_consistency(). */
    void
    parse(dealii::ParameterHandler &prm, const std::string &filename);

    /**
     * Checks across subsections; each failure is an InputError naming the
     * entry and how to fix it.
     */
    void
    check_consistency() const;

    /** The depth the obstacle is pressed to (DOC for the cutter). */
    double
    indentation_depth() const;
  };

  /**
   * Declare, read @p filename (includes expanded) and check. Throws
   * InputError on any problem.
   */
  RunParameters
  read_run_parameters(const std::string &filename);

  /** Same as read_run_parameters() for parameters given as text (tests). */
  RunParameters
  read_run_parameters_from_string(const std::string &text);
} // namespace rockcut

#endif
