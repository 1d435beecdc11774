// The cutting forward model of the discrepancy workflow: a coarse 2D (or
// 3D) FE cut of the simulator per cutting test.
#ifndef rockcut_discrepancy_cutting_model_h
#define rockcut_discrepancy_cutting_model_h

#include <rockcut/discrepancy/effect.h>
#include <rockcut/discrepancy/observations.h>
#include <rockcut/parameters/run_parameters.h>

namespace rockcut
{
  namespace discrepancy
  {
    /** How the workflow simulates a cutting test. */
    struct CuttingModelOptions
    {
      /**
       * Cuts per test, their start positions staggered evenly over one
       * groove cell: the erosion of whole cells makes the window forces of
       * one cut depend on where the cells lie relative to the cutter, and
       * the mean over the staggered cuts averages that out.
       */
      unsigned int realisations = 4;
      /**
       * Where in its share of the cell the realisations start: cut k starts
       * (k + phase) / realisations of a groove cell behind the prm's
       * initial position. The synthetic data use 1/2, so that none of their
       * cuts is one of the fit's (phase 0).
       */
      double phase = 0;
      /** Start of the force window, fraction of the cut length. */
      double window_start = 0.3;
      /** Factor on 'Loading/Cut steps'. */
      unsigned int steps_factor = 1;
    };

    /** The window means of one cutting test, N. */
    struct CuttingPrediction
    {
      /** Mean cutting and normal force over the realisations. */
      double cutting_force = 0, normal_force = 0;
    };

    /**
     * Run cutting test @p test with the model configuration @p c: the cut
     * of @p setup (its sample, mesh, cutter, contact, erosion, solver and
     * loading subsections) with the test's back-rake, chamfer, depth of
     * cut and confining pressure where tests.csv gives them, the rock law
     * of @p c (as it stands: the caller applies the rate effect), the
     * friction coefficient of @p setup plus c.interface_friction and
     * the build-up of c.build_up_thickness on the cutter face. Each cut
     * runs on MPI_COMM_SELF and writes nothing. Throws if a cut does not
     * converge.
     */
    CuttingPrediction
    run_cutting_test(const RunParameters       &setup,
                     const TestSpecification   &test,
                     const ModelConfiguration  &c,
                     const CuttingModelOptions &options);
  } // namespace discrepancy
} // namespace rockcut

#endif
