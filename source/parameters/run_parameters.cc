#include <rockcut/calibration/material_fit.h>
#include <rockcut/calibration/triaxial_data.h>
#include <rockcut/discrepancy/observations.h>
#include <rockcut/parameters/declare_entry.h>
#include <rockcut/parameters/input_error.h>
#include <rockcut/parameters/parameter_file.h>
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/parameters/units.h>

#include <cmath>

namespace rockcut
{
  using units::format_quantity;
  using units::Quantity;

  void
  RunParameters::declare(dealii::ParameterHandler &prm)
  {
    declare_entry(prm,
                  "Simulation type",
                  "cutting",
                  dealii::Patterns::Selection(
                    "cutting|triaxial|calibration|parametric study|"
                    "discrepancy|synthetic data"),
                  "What the run computes: 'cutting' (indentation and "
                  "cutting of the rock sample by the obstacle, the finite "
                  "element solver), 'triaxial' (the triaxial tests of "
                  "subsection 'Triaxial test' at a material point of the "
                  "rock law) or 'calibration' (fit the rock law to the "
                  "triaxial data of subsection 'Calibration') or "
                  "'parametric study' (the cutting run for each cutter "
                  "geometry of subsection 'Parametric study') or "
                  "'discrepancy' (find the effects the rock law misses "
                  "against the data of subsection 'Discrepancy') or "
                  "'synthetic data' (make such data from the rock law with "
                  "hidden effects, subsection 'Synthetic data'). No unit.");
    declare_entry(prm,
                  "Dimension",
                  "2",
                  dealii::Patterns::Integer(2, 3),
                  "Space dimension: 2 (plane strain, cut plane x-y) or "
                  "3. No unit.");
    geometry::RockSampleParameters::declare(prm);
    geometry::MeshRefinementParameters::declare(prm);
    geometry::CutterParameters::declare(prm);
    geometry::ObstacleParameters::declare(prm);
    material::MaterialParameters::declare(prm);
    solver::ErosionParameters::declare(prm);
    solver::HoldDownParameters::declare(prm);
    solver::BoundaryParameters::declare(prm);
    contact::ContactParameters::declare(prm);
    solver::DiscretizationParameters::declare(prm);
    solver::LoadingParameters::declare(prm);
    solver::SolverParameters::declare(prm);
    explicit_dynamics::ExplicitParameters::declare(prm);
    postprocess::OutputParameters::declare(prm);
    triaxial::TriaxialParameters::declare(prm);
    calibration::CalibrationParameters::declare(prm);
    study::ParametricStudyParameters::declare(prm);
    discrepancy::DiscrepancyParameters::declare(prm);
    discrepancy::SyntheticDataParameters::declare(prm);
  }

  void
  RunParameters::parse(dealii::ParameterHandler &prm,
                       const std::string        &filename)
  {
    parameter_file         = filename;
    const std::string type = prm.get("Simulation type");
    simulation_type =
      type == "triaxial"         ? SimulationType::triaxial :
      type == "calibration"      ? SimulationType::calibration :
      type == "parametric study" ? SimulationType::parametric_study :
      type == "discrepancy"      ? SimulationType::discrepancy :
      type == "synthetic data"   ? SimulationType::synthetic_data :
                                   SimulationType::cutting;
    dimension = prm.get_integer("Dimension");
    sample.parse(prm, filename);
    refinement.parse(prm);
    cutter.parse(prm);
    obstacle.parse(prm);
    refinement.band_from_front =
      cutter.pre_cut_groove &&
      obstacle.type == geometry::ObstacleType::pdc_cutter;
    material.parse(prm);
    erosion.parse(prm);
    hold_down.parse(prm);
    boundary.parse(prm);
    contact.parse(prm);
    discretization.parse(prm);
    loading.parse(prm);
    solver.parse(prm);
    explicit_solver.parse(prm);
    explicit_solver.mean_dilatation = discretization.mean_dilatation;
    output.parse(prm);
    triaxial.parse(prm);
    calibration.parse(prm);
    study.parse(prm);
    discrepancy.parse(prm);
    synthetic.parse(prm);
    if (simulation_type == SimulationType::discrepancy)
      {
        discrepancy.tests_file = find_input_file(discrepancy.tests_file,
                                                 filename,
                                                 "Discrepancy/Tests file");
        discrepancy.observations_file =
          find_input_file(discrepancy.observations_file,
                          filename,
                          "Discrepancy/Observations file");
      }
    if (simulation_type == SimulationType::synthetic_data)
      synthetic.tests_file = find_input_file(synthetic.tests_file,
                                             filename,
                                             "Synthetic data/Tests file");
    if (simulation_type == SimulationType::calibration)
      calibration.data_file = find_input_file(calibration.data_file,
                                              filename,
                                              "Calibration/Data file");
    check_consistency();
  }

  double
  RunParameters::indentation_depth() const
  {
    return obstacle.type == geometry::ObstacleType::pdc_cutter ?
             cutter.depth_of_cut :
             obstacle.indentation_depth;
  }

  void
  RunParameters::check_consistency() const
  {
    const bool is_cutter = obstacle.type == geometry::ObstacleType::pdc_cutter;
    const std::string depth_entry =
      is_cutter ? "Cutter/Depth of cut" : "Obstacle/Indentation depth";
    require(indentation_depth() < sample.height,
            depth_entry,
            "the depth (" +
              format_quantity(indentation_depth(), Quantity::length) +
              ") must be below the sample height 'Rock sample/Height' (" +
              format_quantity(sample.height, Quantity::length) +
              "); reduce the depth or make the sample taller");
    require(refinement.floor_levels == 0 ||
              refinement.floor_half_thickness < indentation_depth(),
            "Mesh refinement/Floor band half-thickness",
            "the floor strip (" +
              format_quantity(refinement.floor_half_thickness,
                              Quantity::length) +
              " about the depth of cut " +
              format_quantity(indentation_depth(), Quantity::length) +
              ") would reach the surface; make it thinner than the depth "
              "of cut or set 'Floor refinement levels = 0'");
    require(cutter.build_up_thickness == 0 || dimension == 2,
            "Cutter/Build-up thickness",
            "a build-up is modelled in 2D only; set 'Dimension = 2' or "
            "'Build-up thickness = 0'");
    require(!erosion.enabled || material.damage.enabled ||
              erosion.distortion_limit > 0,
            "Erosion/Enable erosion",
            "nothing can fail: set 'Material/Damage/Enable damage = true' "
            "with a tensile strength or a positive 'Erosion/Distortion "
            "limit'");
    require(solver.time_integration !=
                solver::TimeIntegration::explicit_dynamics ||
              obstacle.direction == geometry::ContactDirection::normal,
            "Obstacle/Contact direction",
            "the explicit engine's penalty contact acts along the obstacle's "
            "normal: set 'normal' or 'Solver/Time integration = "
            "quasi-static'");
    const explicit_dynamics::ExplicitParameters &e = explicit_solver;
    // The corner springs act with a PDC cutter on 2D Q1 meshes and take
    // half a node spring more of the stable step's budget.
    const bool corners =
      solver.time_integration == solver::TimeIntegration::explicit_dynamics &&
      is_cutter && dimension == 2 && discretization.polynomial_degree == 1 &&
      e.corner_contact;
    require(!e.crushed_particles ||
              (solver.time_integration ==
                 solver::TimeIntegration::explicit_dynamics &&
               dimension == 2 && discretization.polynomial_degree == 1),
            "Solver/Explicit/Crushed particles",
            "crushed particles need the explicit engine ('Solver/Time "
            "integration = explicit') in 2D with 'Polynomial degree = 1'; set "
            "it to false");
    require(e.step_factor_squared((corners ? 1.5 : 1.0) +
                                  (e.crushed_particles ? 0.5 : 0.0)) > 0.01,
            "Solver/Explicit/Contact stiffness factor",
            "the stable step needs 1/(1 + 'Local damping') - f kappa/4 > "
            "0.01, f = 1.5 with the cutter's 'Corner contact' (2D, degree "
            "1), else 1, and 0.5 more with 'Crushed particles'; lower the "
            "factor");
    if (simulation_type == SimulationType::calibration)
      {
        // Fail at parse time (and in --validate) on what the fit would
        // reject: unknown or impossible parameters, malformed data.
        const calibration::MaterialFit fit(material,
                                           calibration.fitted_parameters);
        calibration::read_triaxial_data(calibration.data_file,
                                        "Calibration/Data file");
      }
    if (simulation_type == SimulationType::discrepancy)
      {
        const calibration::MaterialFit fit(material,
                                           discrepancy.base_parameters);
        discrepancy::read_observations(
          discrepancy.observations_file,
          discrepancy::read_tests(discrepancy.tests_file,
                                  "Discrepancy/Tests file"),
          "Discrepancy/Observations file");
      }
    if (simulation_type == SimulationType::synthetic_data)
      discrepancy::read_tests(synthetic.tests_file,
                              "Synthetic data/Tests file");
    if (simulation_type == SimulationType::parametric_study)
      {
        require(is_cutter,
                "Simulation type",
                "a parametric study varies the PDC cutter: set 'Obstacle/Type "
                "= PDC cutter'");
        for (const double chamfer : study.chamfer_sizes)
          require(chamfer < cutter.thickness,
                  "Parametric study/Chamfer sizes",
                  format_quantity(chamfer, Quantity::length) +
                    " is not below 'Cutter/Thickness' (" +
                    format_quantity(cutter.thickness, Quantity::length) + ")");
      }
    require(!cutter.pre_cut_groove || is_cutter,
            "Cutter/Pre-cut groove",
            "the groove is the PDC cutter's: set 'Obstacle/Type = PDC cutter'");
    if (!is_cutter || (simulation_type != SimulationType::cutting &&
                       simulation_type != SimulationType::parametric_study))
      return;

    if (dimension == 2)
      require(std::abs(std::sin(cutter.cut_direction)) < 1e-12,
              "Cutter/Cut direction",
              "in 2D the cut runs along x: use 0 deg (+x) or 180 deg (-x)");
    if (cutter.pre_cut_groove)
      {
        require(std::abs(cutter.cut_direction) < 1e-12,
                "Cutter/Pre-cut groove",
                "the pre-cut groove runs from the face x = 0: set 'Cut "
                "direction = 0 deg'");
        require(solver.time_integration ==
                  solver::TimeIntegration::explicit_dynamics,
                "Cutter/Pre-cut groove",
                "only the explicit engine starts in a pre-cut groove: set "
                "'Solver/Time integration = explicit'");
      }
    const double start = cutter.initial_position;
    const double end =
      start + cutter.cut_length * std::cos(cutter.cut_direction);
    if (sample.source == geometry::MeshSource::block)
      {
        require(
          start <= sample.length,
          "Cutter/Initial position",
          "the cutter must start before the far end of the sample (x <= " +
            format_quantity(sample.length, Quantity::length) +
            "), but it is at " + format_quantity(start, Quantity::length));
        require(end >= 0 && end <= sample.length,
                "Cutter/Cut length",
                "the cut ends at x = " +
                  format_quantity(end, Quantity::length) +
                  ", outside the sample [0, " +
                  format_quantity(sample.length, Quantity::length) +
                  "]; shorten the cut or move 'Initial position'");
        if (dimension == 3)
          require(std::abs(cutter.lateral_position) < sample.width / 2,
                  "Cutter/Lateral position",
                  "the cutter axis must lie inside the sample width (|z| < " +
                    format_quantity(sample.width / 2, Quantity::length) + ")");
      }
  }

  namespace
  {
    RunParameters
    parse_declared(dealii::ParameterHandler &prm, const std::string &name)
    {
      RunParameters parameters;
      parameters.parse(prm, name);
      return parameters;
    }
  } // namespace

  RunParameters
  read_run_parameters(const std::string &filename)
  {
    dealii::ParameterHandler prm;
    RunParameters::declare(prm);
    parse_parameter_file(prm, filename);
    return parse_declared(prm, filename);
  }

  RunParameters
  read_run_parameters_from_string(const std::string &text)
  {
    dealii::ParameterHandler prm;
    RunParameters::declare(prm);
    parse_parameter_string(prm, text);
    return parse_declared(prm, "<string>");
  }
} // namespace rockcut
