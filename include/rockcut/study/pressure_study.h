// The confining-pressure study: each geometry's MSE against the pressure
// next to the corresponding-states lower bound, in pressure.csv.
#ifndef rockcut_study_pressure_study_h
#define rockcut_study_pressure_study_h

#include <rockcut/material/rock_material.h>
#include <rockcut/study/parametric_study.h>

#include <ostream>
#include <string>
#include <vector>

namespace rockcut
{
  namespace study
  {
    /**
     * The corresponding-states scaling of a Mohr-Coulomb rock under a
     * uniform confinement p (doc/validation.md): a cut at p is the cut at 0
     * with every stress shifted by p toward the cone's apex, so its specific
     * energy scales as E(p)/E(0) = 1 + (K_p - 1) p/UCS. It is a lower bound
     * on the rise, since it has no chip hold-down.
     */
    struct CorrespondingStates
    {
      /** The model's UCS in Pa: the end of the hardening table, as sigma_c. */
      double ucs = 0;
      /** K_p = (1 + sin phi)/(1 - sin phi). */
      double passive_coefficient = 1;

      /**
       * From subsection "Material": phi the friction angle of "Yield" (for
       * a Drucker-Prager cone with 'Cone match = none', K_p is the cone's
       * own triaxial-compression slope (3 + 2 tan beta)/(3 - tan beta)),
       * and the table's last strength, turned into sigma_c by the
       * Mohr-Coulomb relation for cohesion input.
       */
      static CorrespondingStates
      from_material(const material::MaterialParameters &material);

      /**
       * E(p)/E(p0) = (1 + (K_p - 1) p/UCS)/(1 + (K_p - 1) p0/UCS): the
       * bound at @p p anchored at a measured case at @p p0 (pressures in
       * Pa).
       */
      double
      factor(const double p, const double p0) const;
    };

    /** One case of a pressure study next to its bound. */
    struct PressureRow
    {
      /** The case. */
      CaseResult result;
      /**
       * Pressure (Pa), MSE and its standard error (Pa) of the anchor, the
       * lowest-pressure case of the same geometry and groove level with a
       * finite MSE; NaN if there is none.
       */
      double anchor_pressure = 0, anchor_mse = 0, anchor_error = 0;
      /** factor() from the anchor's pressure to this case's. */
      double factor = 0;
      /** The bound anchor_mse * factor and its error, in Pa. */
      double bound = 0, bound_error = 0;
      /**
       * Measured MSE over the bound and its standard error (first order,
       * the two means independent; 0 for the anchor itself, where the ratio
       * is 1 by construction).
       */
      double ratio = 0, ratio_error = 0;
    };

    /**
     * The rows of @p results, grouped by geometry (chamfer, back-rake) and
     * groove level in their first appearance's order, each group sorted by
     * the pressure.
     */
    std::vector<PressureRow>
    pressure_rows(const std::vector<CaseResult> &results,
                  const CorrespondingStates     &states);

    /** Write the rows to a CSV file (MPa for stresses, Pa for pressures). */
    void
    write_pressure_csv(const std::string              &filename,
                       const std::vector<PressureRow> &rows,
                       const CorrespondingStates      &states);

    /** Print the rows as a table. */
    void
    print_pressure_table(std::ostream                   &out,
                         const std::vector<PressureRow> &rows,
                         const CorrespondingStates      &states);

    /**
     * Draw figure_pressure.png in @p directory (with '/') from @p rows
     * (postprocess::write_pressure_figure(), one series per group); the
     * standard errors as bars when @p errors. Returns an empty string on
     * success, otherwise why the PNG is missing.
     */
    std::string
    pressure_figure(const std::string              &directory,
                    const std::vector<PressureRow> &rows,
                    const bool                      errors);
  } // namespace study
} // namespace rockcut

#endif
