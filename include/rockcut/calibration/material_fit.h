// The material parameters a calibration fits: their names, bounds, scales
// and how each sets a field of the material description.
#ifndef rockcut_calibration_material_fit_h
#define rockcut_calibration_material_fit_h

#include <rockcut/material/rock_material.h>

#include <string>
#include <vector>

namespace rockcut
{
  namespace calibration
  {
    /** The fields of MaterialParameters a fit can vary. */
    enum class FitField
    {
      /** The first value of the hardening table (initial yield strength). */
      youngs_modulus,
      initial_strength,
      /** A later value of the hardening table (index in the table). */
      hardening_value,
      /** Mohr-Coulomb friction angle. */
      friction_angle,
      /** Dilation angle (never above the friction angle). */
      dilation_angle,
      /** Damage initiation fraction between yield and ultimate stress. */
      softening_strain,
      /** Fracture energy G_f of the ductile damage. */
      ductility_pressure
    };

    /** One fitted parameter. */
    struct FitParameter
    {
      /** Name for reports, e.g. "friction angle" or "hardening table 2". */
      std::string name;
      /** The field it sets. */
      FitField field = FitField::friction_angle;
      /** Index into the hardening table (hardening_value only). */
      unsigned int table_index = 0;
      /** Bounds in SI units. */
      double lower = 0, upper = 0;
      /** Starting value in SI units (from the base material). */
      double start = 0;
      /** Unit used in reports ("MPa", "deg", "J/m^2" or ""). */
      std::string unit;
      /** Factor from SI to the report unit. */
      double unit_factor = 1;
    };

    /**
     * Maps a vector of parameter values onto a base material description.
     * The names accepted are "initial strength", "hardening table" (every
     * table value after the first), "friction angle", "dilation angle",
     * "softening strain" and "ductility pressure".
     */
    class MaterialFit
    {
    public:
      /**
       * Set up the fit of @p names on @p base. Throws InputError (naming
       * 'Calibration/Fitted parameters') if a name needs what @p base lacks
       * (damage disabled, a one-point hardening table).
       */
      MaterialFit(const material::MaterialParameters &base,
                  const std::vector<std::string>     &names);

      /** The fitted parameters in order. */
      const std::vector<FitParameter> &
      parameters() const
      {
        return fitted;
      }

      /** The starting values (SI). */
      std::vector<double>
      start_values() const;

      /** The base material with @p values (SI) applied. */
      material::MaterialParameters
      apply(const std::vector<double> &values) const;

    private:
      material::MaterialParameters base;
      std::vector<FitParameter>    fitted;
    };

    /** The names MaterialFit accepts, '|'-separated (for the pattern). */
    std::string
    fit_parameter_names();
  } // namespace calibration
} // namespace rockcut

#endif
