#include <deal.II/base/utilities.h>

#include <rockcut/parameters/units.h>

#include <cctype>
#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

namespace rockcut
{
  namespace units
  {
    namespace
    {
      /** Conversion factors from each accepted unit to SI, per quantity. */
      const std::map<std::string, double> &
      unit_table(const Quantity quantity)
      {
        static const std::map<std::string, double> length   = {{"m", 1.0},
                                                               {"cm", 1e-2},
                                                               {"mm", 1e-3},
                                                               {"um", 1e-6},
                                                               {"in", 0.0254},
                                                               {"ft", 0.3048}};
        static const std::map<std::string, double> pressure = {
          {"Pa", 1.0},
          {"kPa", 1e3},
          {"MPa", 1e6},
          {"GPa", 1e9},
          {"psi", 6894.757293168361},
          {"ksi", 6894757.293168361},
          {"bar", 1e5}};
        static const std::map<std::string, double> angle   = {{"deg",
                                                               M_PI / 180.0},
                                                              {"rad", 1.0}};
        static const std::map<std::string, double> none    = {};
        static const std::map<std::string, double> density = {{"kg/m^3", 1.0},
                                                              {"g/cm^3",
                                                               1000.0}};
        static const std::map<std::string, double> fracture_energy = {
          {"J/m^2", 1.0}, {"N/m", 1.0}, {"N/mm", 1000.0}};
        static const std::map<std::string, double> time     = {{"s", 1.0},
                                                               {"ms", 1e-3},
                                                               {"us", 1e-6}};
        static const std::map<std::string, double> velocity = {{"m/s", 1.0},
                                                               {"cm/s", 1e-2},
                                                               {"mm/s", 1e-3},
                                                               {"in/s", 0.0254},
                                                               {"ft/s", 0.3048},
                                                               {"m/min",
                                                                1.0 / 60}};
        static const std::map<std::string, double> rate     = {{"1/s", 1.0}};
        switch (quantity)
          {
            case Quantity::length:
              return length;
            case Quantity::pressure:
              return pressure;
            case Quantity::angle:
              return angle;
            case Quantity::density:
              return density;
            case Quantity::fracture_energy:
              return fracture_energy;
            case Quantity::time:
              return time;
            case Quantity::velocity:
              return velocity;
            case Quantity::rate:
              return rate;
            default:
              return none;
          }
      }

      /** Factor applied to a bare number of the given quantity. */
      double
      bare_number_factor(const Quantity quantity)
      {
        return quantity == Quantity::angle ? M_PI / 180.0 : 1.0;
      }

      std::string
      quantity_name(const Quantity quantity)
      {
        switch (quantity)
          {
            case Quantity::length:
              return "length";
            case Quantity::pressure:
              return "pressure";
            case Quantity::angle:
              return "angle";
            case Quantity::density:
              return "density";
            case Quantity::fracture_energy:
              return "fracture energy";
            case Quantity::time:
              return "time";
            case Quantity::velocity:
              return "velocity";
            case Quantity::rate:
              return "rate";
            default:
              return "number";
          }
      }

      std::string
      format_number(const double value)
      {
        std::ostringstream s;
        s << std::setprecision(6) << value;
        return s.str();
      }

      /** Bounds of a pattern written in the reader's unit. */
      std::string
      describe_bounds(const Quantity quantity,
                      const double   lower,
                      const double   upper,
                      const bool     open_lower,
                      const bool     open_upper)
      {
        std::ostringstream s;
        s << (open_lower ? "(" : "[")
          << (std::isinf(lower) ? std::string("-inf") :
                                  format_quantity(lower, quantity))
          << ", "
          << (std::isinf(upper) ? std::string("inf") :
                                  format_quantity(upper, quantity))
          << (open_upper ? ")" : "]");
        return s.str();
      }
    } // namespace

    std::string
    default_unit(const Quantity quantity)
    {
      switch (quantity)
        {
          case Quantity::length:
            return "m";
          case Quantity::pressure:
            return "Pa";
          case Quantity::angle:
            return "deg";
          case Quantity::density:
            return "kg/m^3";
          case Quantity::fracture_energy:
            return "J/m^2";
          case Quantity::time:
            return "s";
          case Quantity::velocity:
            return "m/s";
          case Quantity::rate:
            return "1/s";
          default:
            return "";
        }
    }

    std::string
    accepted_units(const Quantity quantity)
    {
      std::string list;
      for (const auto &entry : unit_table(quantity))
        list += (list.empty() ? "" : ", ") + entry.first;
      return list.empty() ? std::string("none") : list;
    }

    double
    parse_quantity(const std::string &text, const Quantity quantity)
    {
      const std::string trimmed  = dealii::Utilities::trim(text);
      std::size_t       consumed = 0;
      double            number   = 0;
      try
        {
          number = std::stod(trimmed, &consumed);
        }
      catch (const std::exception &)
        {
          throw std::invalid_argument("'" + trimmed + "' is not a " +
                                      quantity_name(quantity));
        }
      if (!std::isfinite(number))
        throw std::invalid_argument("'" + trimmed + "' is not finite");

      const std::string unit =
        dealii::Utilities::trim(trimmed.substr(consumed));
      if (unit.empty())
        return number * bare_number_factor(quantity);

      const auto &table = unit_table(quantity);
      const auto  found = table.find(unit);
      if (found == table.end())
        throw std::invalid_argument(
          "unknown unit '" + unit + "' for a " + quantity_name(quantity) +
          "; accepted units: " + accepted_units(quantity));
      return number * found->second;
    }

    std::string
    format_quantity(const double si_value, const Quantity quantity)
    {
      switch (quantity)
        {
          case Quantity::length:
            return format_number(si_value * 1e3) + " mm";
          case Quantity::pressure:
            return format_number(si_value * 1e-6) + " MPa";
          case Quantity::angle:
            return format_number(si_value * 180.0 / M_PI) + " deg";
          case Quantity::density:
            return format_number(si_value) + " kg/m^3";
          case Quantity::fracture_energy:
            return format_number(si_value) + " J/m^2";
          case Quantity::time:
            return format_number(si_value) + " s";
          case Quantity::velocity:
            return format_number(si_value) + " m/s";
          case Quantity::rate:
            return format_number(si_value) + " 1/s";
          default:
            return format_number(si_value);
        }
    }

    QuantityPattern::QuantityPattern(const Quantity quantity,
                                     const double   lower,
                                     const double   upper,
                                     const bool     open_lower,
                                     const bool     open_upper)
      : quantity(quantity)
      , lower(lower)
      , upper(upper)
      , open_lower(open_lower)
      , open_upper(open_upper)
    {}

    bool
    QuantityPattern::match(const std::string &test_string) const
    {
      double value = 0;
      try
        {
          value = parse_quantity(test_string, quantity);
        }
      catch (const std::invalid_argument &)
        {
          return false;
        }
      // Compare with a relative slack so that "3000 psi" typed for a bound
      // given in Pa is not rejected by round-off.
      const double slack = 1e-12 * std::max(std::abs(lower), std::abs(upper));
      const bool   above =
        open_lower ? value > lower + slack * 0 : value >= lower - slack;
      const bool below =
        open_upper ? value < upper - slack * 0 : value <= upper + slack;
      return above && below;
    }

    std::string
    QuantityPattern::description(const OutputStyle) const
    {
      std::string d =
        "[" + quantity_name(quantity) + " in " +
        describe_bounds(quantity, lower, upper, open_lower, open_upper);
      if (quantity != Quantity::dimensionless)
        d += "; units: " + accepted_units(quantity) + "; a bare number is in " +
             default_unit(quantity);
      return d + "]";
    }

    std::unique_ptr<dealii::Patterns::PatternBase>
    QuantityPattern::clone() const
    {
      return std::make_unique<QuantityPattern>(
        quantity, lower, upper, open_lower, open_upper);
    }

    std::vector<std::pair<double, double>>
    parse_table(const std::string &text, const Quantity ordinate)
    {
      std::vector<std::pair<double, double>> table;
      const std::string trimmed = dealii::Utilities::trim(text);
      if (trimmed.empty())
        return table;
      for (const std::string &pair :
           dealii::Utilities::split_string_list(trimmed, ','))
        {
          const auto parts = dealii::Utilities::split_string_list(pair, ':');
          if (parts.size() != 2)
            throw std::invalid_argument("'" + pair +
                                        "' is not of the form 'x : y'");
          table.emplace_back(parse_quantity(parts[0], Quantity::dimensionless),
                             parse_quantity(parts[1], ordinate));
        }
      return table;
    }

    TablePattern::TablePattern(const Quantity ordinate,
                               const double   lower,
                               const double   upper,
                               const bool     allow_empty)
      : ordinate(ordinate)
      , lower(lower)
      , upper(upper)
      , allow_empty(allow_empty)
    {}

    bool
    TablePattern::match(const std::string &test_string) const
    {
      try
        {
          const auto table = parse_table(test_string, ordinate);
          if (table.empty())
            return allow_empty;
          for (const auto &point : table)
            if (point.second < lower || point.second > upper)
              return false;
          return true;
        }
      catch (const std::invalid_argument &)
        {
          return false;
        }
    }

    std::string
    TablePattern::description(const OutputStyle) const
    {
      return "[table of 'x : " + quantity_name(ordinate) +
             "' pairs separated by commas, " + quantity_name(ordinate) +
             " in " + describe_bounds(ordinate, lower, upper, false, false) +
             "; units: " + accepted_units(ordinate) +
             (allow_empty ? "; may be empty" : "") + "]";
    }

    std::unique_ptr<dealii::Patterns::PatternBase>
    TablePattern::clone() const
    {
      return std::make_unique<TablePattern>(ordinate,
                                            lower,
                                            upper,
                                            allow_empty);
    }

    std::vector<double>
    parse_number_list(const std::string &text)
    {
      std::vector<double> numbers;
      for (const std::string &item :
           dealii::Utilities::split_string_list(text, ','))
        numbers.push_back(parse_quantity(item, Quantity::dimensionless));
      return numbers;
    }
  } // namespace units
} // namespace rockcut
