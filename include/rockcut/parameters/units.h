// Physical quantities with unit suffixes for parameter files.
//
// Users type lengths, pressures and angles the way papers state them
// ("0.05 in", "3000 psi", "20 deg"). Everything is converted to SI here, at
// the border of the program; all code behind the parameter structs works in
// m, Pa, rad, kg/m^3 and J/m^2.
#ifndef rockcut_parameters_units_h
#define rockcut_parameters_units_h

#include <deal.II/base/patterns.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace rockcut
{
  namespace units
  {
    /**
     * The kind of physical quantity an entry holds. It decides which unit
     * suffixes are accepted and what a bare number means.
     */
    enum class Quantity
    {
      length,          ///< SI unit m
      pressure,        ///< SI unit Pa (also used for stresses and moduli)
      angle,           ///< SI unit rad, but a bare number means degrees
      dimensionless,   ///< no unit accepted
      density,         ///< SI unit kg/m^3
      fracture_energy, ///< SI unit J/m^2 = N/m
      time,            ///< SI unit s
      velocity,        ///< SI unit m/s
      rate             ///< SI unit 1/s
    };

    /**
     * The unit a bare number (no suffix) is read in, e.g. "m" for lengths and
     * "deg" for angles.
     */
    std::string
    default_unit(const Quantity quantity);

    /**
     * Comma-separated list of the suffixes accepted for @p quantity.
     */
    std::string
    accepted_units(const Quantity quantity);

    /**
     * Parse a number with an optional unit suffix, e.g. "0.05 in" or "3000psi",
     * and return its value in SI units. Throws std::invalid_argument with a
     * message that lists the accepted units when the text is not a number or
     * the unit is unknown.
     */
    double
    parse_quantity(const std::string &text, const Quantity quantity);

    /**
     * Format an SI value in the unit a reader expects for @p quantity (mm for
     * lengths, MPa for pressures, deg for angles), e.g. "1.27 mm".
     */
    std::string
    format_quantity(const double si_value, const Quantity quantity);

    /**
     * A ParameterHandler pattern for one physical quantity with bounds given
     * in SI units. A value matches when it parses with an accepted unit and
     * lies within [lower, upper] (or the open interval, when requested).
     */
    class QuantityPattern : public dealii::Patterns::PatternBase
    {
    public:
      /**
       * Build a pattern for @p quantity within the SI bounds. If
       * @p open_upper is true the upper bound itself is excluded; if
       * @p open_lower is true the lower bound is excluded.
       */
      QuantityPattern(const Quantity quantity,
                      const double   lower,
                      const double   upper,
                      const bool     open_lower = false,
                      const bool     open_upper = false);

      /** Return whether @p test_string is a valid quantity within bounds. */
      bool
      match(const std::string &test_string) const override;

      /** A description naming the bounds and the accepted units. */
      std::string
      description(const OutputStyle style = Machine) const override;

      /** Return a copy of this pattern. */
      std::unique_ptr<dealii::Patterns::PatternBase>
      clone() const override;

    private:
      Quantity quantity;
      double   lower;
      double   upper;
      bool     open_lower;
      bool     open_upper;
    };

    /**
     * A table of (abscissa : ordinate) pairs separated by commas, e.g.
     * "0 : 60 MPa, 0.002 : 80 MPa". The abscissa is dimensionless, the
     * ordinate a quantity of the given kind within SI bounds.
     */
    class TablePattern : public dealii::Patterns::PatternBase
    {
    public:
      /** Build a pattern whose ordinates are of kind @p ordinate. */
      TablePattern(const Quantity ordinate,
                   const double   lower,
                   const double   upper,
                   const bool     allow_empty);

      /** Return whether @p test_string parses as a table within bounds. */
      bool
      match(const std::string &test_string) const override;

      /** A description of the syntax and bounds. */
      std::string
      description(const OutputStyle style = Machine) const override;

      /** Return a copy of this pattern. */
      std::unique_ptr<dealii::Patterns::PatternBase>
      clone() const override;

    private:
      Quantity ordinate;
      double   lower;
      double   upper;
      bool     allow_empty;
    };

    /**
     * Parse a table written as described in TablePattern. Ordinates are
     * returned in SI units. Throws std::invalid_argument on syntax errors.
     */
    std::vector<std::pair<double, double>>
    parse_table(const std::string &text, const Quantity ordinate);

    /**
     * Parse a comma-separated list of plain numbers (no units), e.g. a
     * direction vector "1, 0, 0".
     */
    std::vector<double>
    parse_number_list(const std::string &text);
  } // namespace units
} // namespace rockcut

#endif
