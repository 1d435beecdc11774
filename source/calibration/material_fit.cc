#include <rockcut/calibration/material_fit.h>
#include <rockcut/parameters/input_error.h>

#include <algorithm>
#include <cmath>

namespace rockcut
{
  namespace calibration
  {
    namespace
    {
      const std::string entry  = "Calibration/Fitted parameters";
      const double      degree = M_PI / 180;

      FitParameter
      make_parameter(const std::string &name,
                     const FitField     field,
                     const double       start,
                     const double       lower,
                     const double       upper,
                     const std::string &unit,
                     const double       unit_factor)
      {
        FitParameter p;
        p.name        = name;
        p.field       = field;
        p.start       = start;
        p.lower       = lower;
        p.upper       = upper;
        p.unit        = unit;
        p.unit_factor = unit_factor;
        return p;
      }
    } // namespace

    std::string
    fit_parameter_names()
    {
      return "Young's modulus|initial strength|hardening table|friction angle|dilation "
             "angle|softening strain|ductility pressure";
    }

    MaterialFit::MaterialFit(const material::MaterialParameters &base,
                             const std::vector<std::string>     &names)
      : base(base)
    {
      const auto  &table = base.hardening.table;
      const double mpa   = 1e-6;
      for (const std::string &name : names)
        {
          if (name == "Young's modulus")
            fitted.push_back(make_parameter(name,
                                            FitField::youngs_modulus,
                                            base.elasticity.youngs_modulus,
                                            1e9,
                                            500e9,
                                            "GPa",
                                            1e-9));
          else if (name == "initial strength")
            fitted.push_back(make_parameter(name,
                                            FitField::initial_strength,
                                            table.front().second,
                                            1e6,
                                            2e9,
                                            "MPa",
                                            mpa));
          else if (name == "hardening table")
            {
              require(table.size() > 1,
                      entry,
                      "'hardening table' fits the table values after the "
                      "first, but 'Material/Hardening/Table' has one point; "
                      "give the table the strain points to fit");
              for (unsigned int i = 1; i < table.size(); ++i)
                {
                  FitParameter p =
                    make_parameter("hardening table " + std::to_string(i),
                                   FitField::hardening_value,
                                   table[i].second,
                                   1e6,
                                   2e9,
                                   "MPa",
                                   mpa);
                  p.table_index = i;
                  fitted.push_back(p);
                }
            }
          else if (name == "friction angle")
            fitted.push_back(make_parameter(name,
                                            FitField::friction_angle,
                                            base.yield.friction_angle,
                                            1 * degree,
                                            70 * degree,
                                            "deg",
                                            1 / degree));
          else if (name == "dilation angle")
            fitted.push_back(make_parameter(name,
                                            FitField::dilation_angle,
                                            base.yield.dilation_angle,
                                            0,
                                            70 * degree,
                                            "deg",
                                            1 / degree));
          else if (name == "softening strain" || name == "ductility pressure")
            {
              require(base.softening.enabled,
                      entry,
                      "'" + name +
                        "' needs softening: set 'Material/Softening/Enable "
                        "softening = true'");
              if (name == "softening strain")
                fitted.push_back(make_parameter(name,
                                                FitField::softening_strain,
                                                base.softening.softening_strain,
                                                1e-4,
                                                10.0,
                                                "",
                                                1));
              else
                fitted.push_back(
                  make_parameter(name,
                                 FitField::ductility_pressure,
                                 base.softening.ductility_pressure,
                                 0.1e6,
                                 10e9,
                                 "MPa",
                                 mpa));
            }
          else
            throw InputError(entry + ": unknown parameter '" + name +
                             "'; allowed: " + fit_parameter_names());
        }
      require(!fitted.empty(), entry, "name at least one parameter to fit");
      for (FitParameter &p : fitted)
        p.start = std::clamp(p.start, p.lower, p.upper);
    }

    std::vector<double>
    MaterialFit::start_values() const
    {
      std::vector<double> values;
      for (const auto &p : fitted)
        values.push_back(p.start);
      return values;
    }

    material::MaterialParameters
    MaterialFit::apply(const std::vector<double> &values) const
    {
      material::MaterialParameters m = base;
      for (unsigned int i = 0; i < fitted.size(); ++i)
        {
          const double v = values[i];
          switch (fitted[i].field)
            {
              case FitField::youngs_modulus:
                m.elasticity.youngs_modulus = v;
                break;
              case FitField::initial_strength:
                m.hardening.table.front().second = v;
                break;
              case FitField::hardening_value:
                m.hardening.table[fitted[i].table_index].second = v;
                break;
              case FitField::friction_angle:
                m.yield.friction_angle = v;
                break;
              case FitField::dilation_angle:
                m.yield.dilation_angle = v;
                break;
              case FitField::softening_strain:
                m.softening.softening_strain = v;
                break;
              case FitField::ductility_pressure:
                m.softening.ductility_pressure = v;
                break;
            }
        }
      // The potential may not be steeper than the cone.
      m.yield.dilation_angle =
        std::min(m.yield.dilation_angle, m.yield.friction_angle);
      return m;
    }
  } // namespace calibration
} // namespace rockcut
