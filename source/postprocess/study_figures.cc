#include <rockcut/postprocess/gnuplot.h>
#include <rockcut/postprocess/study_figures.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iomanip>
#include <set>
#include <sstream>

namespace rockcut
{
  namespace postprocess
  {
    namespace
    {
      using Key = std::function<double(const StudyPoint &)>;

      double
      chamfer_in(const StudyPoint &p)
      {
        return p.chamfer_size / 0.0254;
      }

      double
      back_rake(const StudyPoint &p)
      {
        return p.back_rake_deg;
      }

      std::set<double>
      distinct(const std::vector<StudyPoint> &points, const Key &key)
      {
        std::set<double> values;
        for (const auto &p : points)
          values.insert(std::round(key(p) * 1e6) / 1e6);
        return values;
      }

      std::string
      label(const double value, const std::string &unit)
      {
        std::ostringstream s;
        s << std::setprecision(4) << value << ' ' << unit;
        return s.str();
      }

      double
      pressure_mpa(const StudyPoint &p)
      {
        return p.confining_pressure / 1e6;
      }

      /**
       * What a legend entry adds for the pressure of @p p: nothing in a
       * study at one pressure.
       */
      std::string
      pressure_suffix(const StudyPoint &p, const bool several_pressures)
      {
        return several_pressures ? ", " + label(pressure_mpa(p), "MPa") : "";
      }

      /**
       * MSE and nominal MSE against @p x, one pair of lines per value of
       * @p series and, with several pressures, per pressure.
       */
      std::string
      mse_figure(const std::string             &directory,
                 const std::string             &name,
                 const std::vector<StudyPoint> &points,
                 const Key                     &x,
                 const std::string             &x_label,
                 const Key                     &series,
                 const std::string             &series_unit)
      {
        std::ofstream gp(directory + name + ".gp");
        gp << gnuplot_header(name,
                             "MSE against " + x_label,
                             x_label,
                             "MSE (MPa)");
        const bool   several = distinct(points, pressure_mpa).size() > 1;
        std::string  plot    = "plot ";
        unsigned int block   = 0;
        for (const double s : distinct(points, series))
          for (const double pressure : distinct(points, pressure_mpa))
            {
              std::vector<std::pair<double, const StudyPoint *>> sorted;
              for (const auto &p : points)
                if (std::abs(series(p) - s) < 1e-6 &&
                    std::abs(pressure_mpa(p) - pressure) < 1e-6)
                  sorted.emplace_back(x(p), &p);
              if (sorted.empty())
                continue;
              std::sort(sorted.begin(), sorted.end());
              gp << "$b" << block << " << EOD\n";
              for (const auto &[value, p] : sorted)
                gp << value << ',' << p->mse << ',' << p->mse_nominal << '\n';
              gp << "EOD\n";
              const std::string title =
                label(s, series_unit) +
                pressure_suffix(*sorted[0].second, several);
              plot += std::string(block ? ", " : "") + "$b" +
                      std::to_string(block) +
                      " using 1:2 with linespoints lw 2 pt 7 title 'MSE, " +
                      title + "', $b" + std::to_string(block) +
                      " using 1:3 with linespoints dt 2 pt 6 title 'nominal "
                      "MSE, " +
                      title + "'";
              ++block;
            }
        gp << "set yrange [0:*]\n" << plot << "\n";
        gp.close();
        return run_gnuplot(directory, name);
      }

      /** Fn against Fc samples and trend lines, one per value of @p key. */
      std::string
      force_figure(const std::string             &directory,
                   const std::string             &name,
                   const std::vector<StudyPoint> &points,
                   const Key                     &key,
                   const std::string             &unit,
                   const std::string             &what)
      {
        std::ofstream gp(directory + name + ".gp");
        gp << gnuplot_header(name,
                             "Fn against Fc in the steady window, per " + what,
                             "cutting force Fc (N)",
                             "normal force Fn (N)")
           << "set xrange [0:*]\nset yrange [0:*]\n";
        const bool  several = distinct(points, pressure_mpa).size() > 1;
        std::string plot    = "plot ";
        for (unsigned int i = 0; i < points.size(); ++i)
          {
            const auto       &p = points[i];
            const double      k = normal_to_cutting_slope(directory + p.name +
                                                     "/window_samples.csv");
            const std::string title =
              label(key(p), unit) + pressure_suffix(p, several);
            plot += std::string(i ? ", " : "") + "'" + p.name +
                    "/window_samples.csv' every ::1 using 2:3 with points pt "
                    "7 ps 0.6 lc " +
                    std::to_string(i + 1) + " title '" + title + "', " +
                    std::to_string(k) + "*x with lines lw 2 lc " +
                    std::to_string(i + 1) + " title sprintf('" + title +
                    ": Fn = %.3f Fc', " + std::to_string(k) + ")";
          }
        gp << plot << "\n";
        gp.close();
        return run_gnuplot(directory, name);
      }

      /** The mean resultant force per back-rake, as vectors. */
      std::string
      direction_figure(const std::string             &directory,
                       const std::vector<StudyPoint> &points)
      {
        const std::string name = "figure_13";
        std::ofstream     gp(directory + name + ".gp");
        gp << gnuplot_header(name,
                             "Mean resultant force on the cutter, per "
                             "back-rake",
                             "cutting force Fc (N)",
                             "normal force Fn (N)")
           << "set size ratio -1\nset xrange [0:*]\nset yrange [0:*]\n";
        const bool  several = distinct(points, pressure_mpa).size() > 1;
        std::string plot    = "plot ";
        for (unsigned int i = 0; i < points.size(); ++i)
          {
            const auto  &p = points[i];
            const double angle =
              std::atan2(p.normal_force, p.cutting_force) * 180 / M_PI;
            gp << "$v" << i << " << EOD\n0,0," << p.cutting_force << ','
               << p.normal_force << "\nEOD\n";
            plot += std::string(i ? ", " : "") + "$v" + std::to_string(i) +
                    " using 1:2:3:4 with vectors head filled lw 2 lc " +
                    std::to_string(i + 1) + " title '" +
                    label(p.back_rake_deg, "deg") + " back-rake" +
                    pressure_suffix(p, several) + ": " + label(angle, "deg") +
                    " from Fc'";
          }
        gp << plot << "\n";
        gp.close();
        return run_gnuplot(directory, name);
      }
    } // namespace

    double
    normal_to_cutting_slope(const std::string &samples_csv)
    {
      std::ifstream in(samples_csv);
      std::string   line;
      std::getline(in, line);
      double fc_fn = 0, fc_fc = 0;
      while (std::getline(in, line))
        {
          std::istringstream s(line);
          double             x, fc, fn;
          char               comma;
          if (s >> x >> comma >> fc >> comma >> fn)
            {
              fc_fn += fc * fn;
              fc_fc += fc * fc;
            }
        }
      return fc_fc > 0 ? fc_fn / fc_fc : 0;
    }

    std::string
    write_study_figures(const std::string             &directory,
                        const std::vector<StudyPoint> &points)
    {
      std::string problems;
      auto        note = [&](const std::string &problem) {
        if (!problem.empty())
          problems += (problems.empty() ? "" : "; ") + problem;
      };
      if (distinct(points, chamfer_in).size() > 1)
        {
          note(mse_figure(directory,
                          "figure_6",
                          points,
                          chamfer_in,
                          "chamfer size (in)",
                          back_rake,
                          "deg"));
          note(force_figure(
            directory, "figure_8", points, chamfer_in, "in", "chamfer"));
        }
      if (distinct(points, back_rake).size() > 1)
        {
          note(mse_figure(directory,
                          "figure_10",
                          points,
                          back_rake,
                          "back-rake angle (deg)",
                          chamfer_in,
                          "in"));
          note(force_figure(
            directory, "figure_12", points, back_rake, "deg", "back-rake"));
          note(direction_figure(directory, points));
        }
      return problems;
    }

    std::string
    write_pressure_figure(const std::string                 &directory,
                          const std::vector<PressureSeries> &series,
                          const bool                         errors)
    {
      const std::string name = "figure_pressure";
      std::ofstream     gp(directory + name + ".gp");
      gp << gnuplot_header(name,
                           "MSE against the confining pressure",
                           "confining pressure (MPa)",
                           "MSE (MPa)")
         << "set key inside top left box opaque\nset yrange [0:*]\n"
            "set offsets graph 0.05, graph 0.05, graph 0.1, 0\n";
      std::string plot = "plot ";
      for (unsigned int i = 0; i < series.size(); ++i)
        {
          // Columns: pressure, MSE, its standard error, bound (NaN where
          // not known: gnuplot leaves such a bar or point out).
          const std::string block  = "$p" + std::to_string(i);
          const std::string colour = " lc " + std::to_string(i + 1);
          gp << block << " << EOD\n" << std::setprecision(9);
          for (const PressureSample &s : series[i].samples)
            gp << s.pressure << ',' << s.mse << ',' << s.mse_error << ','
               << s.bound << '\n';
          gp << "EOD\n";
          plot +=
            std::string(i ? ", " : "") + block +
            (errors ?
               " using 1:2:3 with yerrorbars pt 7" + colour +
                 " title 'MSE +- standard error, " + series[i].title + "', " +
                 block + " using 1:2 with lines lw 2" + colour + " notitle" :
               " using 1:2 with linespoints lw 2 pt 7" + colour +
                 " title 'MSE, " + series[i].title + "'") +
            ", " + block + " using 1:4 with lines dt 2 lw 2" + colour +
            " title 'corresponding-states lower bound, " + series[i].title +
            "'";
        }
      gp << plot << "\n";
      gp.close();
      return run_gnuplot(directory, name);
    }
  } // namespace postprocess
} // namespace rockcut
