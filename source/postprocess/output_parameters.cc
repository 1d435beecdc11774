#include <rockcut/parameters/declare_entry.h>
#include <rockcut/parameters/input_error.h>
#include <rockcut/postprocess/output_parameters.h>

#include <cstdlib>

namespace rockcut
{
  namespace postprocess
  {
    void
    OutputParameters::declare(ParameterHandler &prm)
    {
      prm.enter_subsection("Output");
      declare_entry(prm,
                    "Output directory",
                    "output",
                    Patterns::Anything(),
                    "Directory for forces.csv, summary.json, "
                    "original.prm and the visualization files, relative "
                    "to the current directory.");
      declare_entry(
        prm,
        "Existing directory",
        "keep",
        Patterns::Selection("keep|overwrite"),
        "What happens to earlier results in the output directory: 'keep' "
        "renames the directory to <name>.previous-N before the run, "
        "'overwrite' writes into it.");
      declare_entry(prm,
                    "Visualization format",
                    "vtu",
                    Patterns::Selection("vtu|hdf5|none"),
                    "Graphical output: 'vtu' (one .vtu per rank and a "
                    ".pvtu record per step), 'hdf5' (one .h5 file per "
                    "step and an .xdmf index), or 'none'.");
      declare_entry(prm,
                    "Visualization interval",
                    "0",
                    Patterns::Integer(0, 100000),
                    "Write graphical output every this many load steps; "
                    "0 writes only the last step. No unit.");
      declare_entry(prm,
                    "Screen output",
                    "normal",
                    Patterns::Selection("normal|test"),
                    "'normal': a progress line per step and a timer "
                    "summary. 'test': only results and self-check "
                    "verdicts, rounded, without timings or iteration "
                    "counts, for the test suite.");
      declare_entry(
        prm,
        "Steady window start",
        "auto",
        Patterns::Anything(),
        "Start of the window over which summary.json averages the forces and "
        "computes the MSE, as a fraction of the cut length in [0, 0.999) "
        "(dimensionless), or 'auto': the cut distance at which the whole "
        "cutter is engaged (its lowest point has crossed the sample's front "
        "face x = 0), reported as steady if the mean cutting and normal "
        "forces of the window's first and second halves agree within 10 %. "
        "Either way the window ends where the cutter's stop ramp begins "
        "(explicit engine).");
      prm.leave_subsection();
    }

    void
    OutputParameters::parse(ParameterHandler &prm)
    {
      prm.enter_subsection("Output");
      directory                = prm.get("Output directory");
      keep_previous            = prm.get("Existing directory") == "keep";
      const std::string f      = prm.get("Visualization format");
      format                   = f == "vtu"  ? VisualizationFormat::vtu :
                                 f == "hdf5" ? VisualizationFormat::hdf5 :
                                               VisualizationFormat::none;
      interval                 = prm.get_integer("Visualization interval");
      test_output              = prm.get("Screen output") == "test";
      const std::string window = prm.get("Steady window start");
      if (window == "auto")
        steady_window_start = -1;
      else
        {
          char *end           = nullptr;
          steady_window_start = std::strtod(window.c_str(), &end);
          require(end != window.c_str() && *end == '\0' &&
                    steady_window_start >= 0 && steady_window_start < 0.999,
                  "Output/Steady window start",
                  "'" + window +
                    "' is neither 'auto' nor a fraction of the cut length in "
                    "[0, 0.999)");
        }
      prm.leave_subsection();
    }
  } // namespace postprocess
} // namespace rockcut
