#include <rockcut/calibration/calibration_parameters.h>
#include <rockcut/calibration/material_fit.h>
#include <rockcut/parameters/declare_entry.h>

namespace rockcut
{
  namespace calibration
  {
    void
    CalibrationParameters::declare(ParameterHandler &prm)
    {
      prm.enter_subsection("Calibration");
      declare_entry(prm,
                    "Data file",
                    "",
                    Patterns::Anything(),
                    "Triaxial data to fit, a CSV file with the columns "
                    "confinement_Pa, axial_strain, deviatoric_stress_Pa, "
                    "deviatoric_stress_sigma_Pa and optionally "
                    "volumetric_strain, volumetric_strain_sigma (SI, "
                    "compression positive; '#' starts a comment line). A "
                    "relative path is looked up beside the parameter file, "
                    "then beside the files it includes, then in the current "
                    "directory.");
      declare_entry(
        prm,
        "Fitted parameters",
        "friction angle, initial strength, hardening table",
        Patterns::MultipleSelection(fit_parameter_names()),
        "Material parameters the fit varies, starting from the values in "
        "subsection Material: 'initial strength' (first value of "
        "'Material/Hardening/Table'), 'hardening table' (every later value, "
        "at the table's fixed strains), 'friction angle', 'dilation angle', "
        "'Young's modulus', 'softening strain' and 'ductility pressure' "
        "(of subsection 'Material/Softening'). No unit.");
      declare_entry(prm,
                    "Fit volumetric strain",
                    "true",
                    Patterns::Bool(),
                    "Whether measured volumetric strains (where the data "
                    "give them with a positive sigma) enter the misfit.");
      declare_entry(prm,
                    "Maximum iterations",
                    "200",
                    Patterns::Integer(1, 100000),
                    "Iteration limit of the Levenberg-Marquardt solver "
                    "(Ceres); reaching it is reported as non-convergence. "
                    "No unit.");
      declare_entry(prm,
                    "Calibrated material file",
                    "calibrated_material.prm",
                    Patterns::FileName(),
                    "Name of the parameter file, written in the output "
                    "directory, that holds subsection Material with the "
                    "fitted values; cutting runs include it. No unit.");
      prm.leave_subsection();
    }

    void
    CalibrationParameters::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Calibration");
      data_file = prm.get("Data file");
      fitted_parameters =
        Utilities::split_string_list(prm.get("Fitted parameters"), ',');
      fit_volumetric_strain    = prm.get_bool("Fit volumetric strain");
      max_iterations           = prm.get_integer("Maximum iterations");
      calibrated_material_file = prm.get("Calibrated material file");
      prm.leave_subsection();
    }
  } // namespace calibration
} // namespace rockcut
