#ifndef rockcut_discrepancy_observations_h
#define rockcut_discrepancy_observations_h

#include <rockcut/discrepancy/effect.h>
#include <rockcut/discrepancy/parametric_model.h>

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
      /** Axial strain rate, 1/s (triaxial). */
      double strain_rate = 1e-5;
    };

    /**
     * Read tests.csv: a header naming at least test_id, kind (triaxial or
     * cutting), confinement_Pa and strain_rate_per_s, then one row per
     * test. Throws InputError naming the file, the line and the entry
     * @p entry on a malformed row, a duplicate id or a cutting test (the
     * cutting forward model of the workflow is not built yet).
     */
    std::vector<TestSpecification>
    read_tests(const std::string &filename, const std::string &entry);

    /** Write @p tests in the format read_tests() reads. */
    void
    write_tests(const std::string                    &filename,
                const std::vector<TestSpecification> &tests);

    /**
     * Read observations.csv, long format: test_id, channel, x, y, unit,
     * sigma, block. The channels are deviatoric_stress (x the axial
     * strain) and volumetric_strain (x the axial strain); units Pa, kPa,
     * MPa, GPa, or 1 for strains (y and sigma are converted to SI); blocks
     * pre-peak, peak, post-peak or steady. sigma must be positive and the
     * test must be in @p tests.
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
