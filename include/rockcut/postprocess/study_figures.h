// The parametric study's figures (the paper's figures 6, 8, 10, 12 and 13,
// and the MSE against the confining pressure), drawn with gnuplot.
#ifndef rockcut_postprocess_study_figures_h
#define rockcut_postprocess_study_figures_h

#include <string>
#include <vector>

namespace rockcut
{
  namespace postprocess
  {
    /** What the figures need of one converged case. */
    struct StudyPoint
    {
      /** Its directory name inside the study directory. */
      std::string name;
      /** Chamfer size in m. */
      double chamfer_size = 0;
      /** Back-rake angle in deg. */
      double back_rake_deg = 0;
      /** MSE and nominal MSE in MPa. */
      double mse = 0, mse_nominal = 0;
      /** Mean cutting and normal forces in N. */
      double cutting_force = 0, normal_force = 0;
      /** Confining pressure in Pa. */
      double confining_pressure = 0;
    };

    /** One pressure of a series of figure_pressure. */
    struct PressureSample
    {
      /** Confining pressure in MPa. */
      double pressure = 0;
      /** MSE, its standard error and the lower bound there, in MPa. */
      double mse = 0, mse_error = 0, bound = 0;
    };

    /** The pressures of one geometry, for figure_pressure. */
    struct PressureSeries
    {
      /** The legend's name of the geometry. */
      std::string title;
      /** Its cases, by increasing pressure. */
      std::vector<PressureSample> samples;
    };

    /**
     * Least-squares slope k of Fn = k Fc through the origin over the
     * window samples of @p samples_csv (columns cut_distance_m, Fc_N,
     * Fn_N); 0 if there are none.
     */
    double
    normal_to_cutting_slope(const std::string &samples_csv);

    /**
     * Write gnuplot scripts and PNGs into @p directory: if the cases have
     * more than one chamfer size, figure_6 (MSE against chamfer) and
     * figure_8 (Fn against Fc samples of the steady windows with a trend
     * line through the origin per chamfer); if more than one back-rake,
     * figure_10 (MSE against back-rake), figure_12 (Fn against Fc per
     * back-rake) and figure_13 (the mean resultant force direction per
     * back-rake). With more than one confining pressure every legend
     * entry names its pressure, and the MSE figures draw one line per
     * pressure and series. Returns an empty string on success, otherwise
     * why PNGs are missing (the scripts are kept).
     */
    std::string
    write_study_figures(const std::string             &directory,
                        const std::vector<StudyPoint> &points);

    /**
     * Write figure_pressure.gp and .png into @p directory: per series the
     * MSE against the confining pressure (with its standard errors as bars
     * when @p errors) and the lower bound as a dashed line. Returns an empty
     * string on success, otherwise why the PNG is missing.
     */
    std::string
    write_pressure_figure(const std::string                 &directory,
                          const std::vector<PressureSeries> &series,
                          const bool                         errors);
  } // namespace postprocess
} // namespace rockcut

#endif
