// Parameters of element erosion (subsection "Erosion").
#ifndef rockcut_solver_erosion_parameters_h
#define rockcut_solver_erosion_parameters_h

#include <deal.II/base/parameter_handler.h>

namespace rockcut
{
  namespace solver
  {
    using namespace dealii;

    /** When a cell counts as failed. */
    enum class FailureCriterion
    {
      /** Failure at any one integration point (ABAQUS default). */
      any_point,
      /** Failure at every integration point. */
      all_points
    };

    /** Why a material point (or a cell) fails. */
    enum class FailureMode
    {
      /** It does not. */
      none,
      /** An open tensile crack: D at its cap and sigma_1 >= 0. */
      crack,
      /** The distortion limit of the mesh: kappa >= the limit. */
      distortion
    };

    /**
     * Parameters of subsection "Erosion": when failed cells are removed and
     * what happens around them.
     */
    struct ErosionParameters
    {
      /** Whether failed cells are removed. */
      bool enabled = false;
      /** Which integration points must fail. */
      FailureCriterion criterion = FailureCriterion::any_point;
      /**
       * The distortion limit: the equivalent plastic strain at which a
       * cell is removed as too distorted to compute (0: unused). A mesh
       * control, not a material failure; such removals are counted apart.
       */
      double distortion_limit = 0;
      /**
       * Whether the distortion limit is a slip across a band of the
       * softening's band width L: a point whose softening strain has the
       * factor L/h reaches it at the limit times L/h.
       */
      bool distortion_as_slip = false;
      /**
       * The Jacobian limit: a cell whose smallest integration-point det F
       * falls below it is removed as too distorted (explicit runs; 0:
       * unused). Counted with the distortion limit; applied in every cell.
       */
      double jacobian_limit = 0.2;
      /**
       * The time step limit: a cell whose stable time step (from its
       * current shape) falls below this fraction of its reference one is
       * removed as too distorted (explicit runs; 0: unused). Counted with
       * the distortion limit; applied in every cell.
       */
      double time_step_limit = 0;
      /** Whether only cells in the groove band may fail. */
      bool groove_band_only = true;
      /** Whether loose fragments are removed. */
      bool remove_fragments = true;
      /**
       * Whether an open crack fails its cell only where the mud reaches it
       * (a face on a pressurised boundary or on a vented eroded cell); a
       * sealed crack stays as a damaged cell that carries compression.
       */
      bool sealed_cracks_stay = true;
      /**
       * How often a load step is solved again at the same load after cells
       * were removed, before the load advances.
       */
      unsigned int max_passes = 4;
      /**
       * Sub-steps over which the forces of removed cells are released when
       * the plain solve after a removal fails (0: no ramp).
       */
      unsigned int release_ramp_steps = 0;

      /** Declare the entries of subsection "Erosion". */
      static void
      declare(ParameterHandler &prm);
      /** Read the entries of subsection "Erosion". */
      void
      parse(ParameterHandler &prm);
    };
  } // namespace solver
} // namespace rockcut

#endif
