#ifndef rockcut_discrepancy_observations_h
#define rockcut_discrepancy_observations_h

#include <rockcut/discrepancy/effect.h>
#include <rockcut/discrepancy/parametric_model.h>

#include <limits>
#include <string>
#include <vector>

namespace rockcut
{
  namespace discrepancy
  {
    /** One row of tests.csv: a test and its configuration (SI). */
    struct TestSpecification
    {
      /** Unique id, referenced by observations.csv. */
      std::string id;
      /** Triaxial or cutting. */
      TestKind kind = TestKind::triaxial;
      /** Confining pressure, Pa (compression positive). */
      double confinement = 0;
      /**
       * Axial strain rate, 1/s (triaxial); for a cutting test the
       * equivalent strain rate of the cut, cutting speed over depth of cut.
       */
      double strain_rate = 1e-5;
      /** Back-rake angle, rad (cutting; NaN: as in the prm). */
      double back_rake = std::numeric_limits<double>::quiet_NaN();
      /** Chamfer size, m (cutting; NaN: as in the prm). */
      double chamfer = std::numeric_limits<double>::quiet_NaN();
      /** Depth of cut, m (cutting; NaN: as in the prm). */
      double depth_of_cut = std::numeric_limits<double>::quiet_NaN();
    };

    /** Whether @p channel is measured in cutting tests (else triaxial). */
    bool
    is_cutting_channel(const std::string &channel);

    /**
     * Read tests.csv: a header naming at least test_id, kind (triaxial or
     * cutting), confinement_Pa (the confining or downhole pressure) and
     * strain_rate_per_s, then one row per test. Cutting tests may give
     * back_rake_deg, chamfer_m and depth_of_cut_m (an empty cell or a
     * missing column: the value of the prm's subsection Cutter). Throws
     * InputError naming the file, the line and the entry @p entry on a
     * malformed row or a duplicate id.
     */
    std::vector<TestSpecification>
    read_tests(const std::string &filename, const std::string &entry);

    /** Write @p tests in the format read_tests() reads. */
    void
    write_tests(const std::string                    &filename,
                const std::vector<TestSpecification> &tests);

    /**
     * Read observations.csv, long format: test_id, channel, x, y, unit,
     * sigma, block. The channels of triaxial tests are deviatoric_stress
     * and volumetric_strain (x the axial strain); those of cutting tests
     * cutting_force and normal_force, the means over the steady window (x
     * unused). Units Pa, kPa, MPa, GPa, N, kN, or 1 for strains (y and
     * sigma are converted to SI); blocks pre-peak, peak, post-peak or
     * steady. sigma must be positive and the test must be in @p tests, of
     * the kind its channel belongs to.
     */
    std::vector<ObservationInfo>
    read_observations(const std::string                    &filename,
                      const std::vector<TestSpecification> &tests,
                      const std::string                    &entry);

    /** Write @p observations (SI, unit Pa or 1). */
    void
    write_observations(const std::string                  &filename,
                       const std::vector<ObservationInfo> &observations);
  } // namespace discrepancy
} // namespace rockcut

#endif
