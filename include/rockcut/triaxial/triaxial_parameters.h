// Parameters of the triaxial compression mode, subsection "Triaxial test".
#ifndef rockcut_triaxial_triaxial_parameters_h
#define rockcut_triaxial_triaxial_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <vector>

namespace rockcut
{
  namespace triaxial
  {
    using namespace dealii;

    /** How a triaxial test is simulated. */
    enum class TriaxialMethod
    {
      material_point, ///< one point of the law, lateral stress by Newton
      finite_element  ///< a 3D FE cylinder with the cutting runs' solver
    };

    /**
     * Parameters of subsection "Triaxial test": the confinements, the axial
     * strain path and the material-point driver's characteristic length.
     */
    struct TriaxialParameters
    {
      /** Confining pressures in Pa (compression positive). */
      std::vector<double> confinements = {0.0};
      /** Axial strain at the end of each test (compression positive). */
      double max_axial_strain = 0.01;
      /** Equal axial strain increments per test. */
      unsigned int n_steps = 400;
      /**
       * Characteristic length in m of the material point: the crack-band
       * width over which the fracture energy of the damage is spread.
       */
      double characteristic_length = 0.001;
      /** Material point or FE cylinder. */
      TriaxialMethod method = TriaxialMethod::material_point;
      /** Diameter of the FE cylinder in m. */
      double specimen_diameter = 0.0254;
      /** Length of the FE cylinder in m. */
      double specimen_length = 0.0508;
      /** Global refinements of the FE cylinder's coarse mesh (>= 1). */
      unsigned int specimen_refinements = 1;

      /** Declare the entries of subsection "Triaxial test". */
      static void
      declare(ParameterHandler &prm);
      /** Read the entries of subsection "Triaxial test". */
      void
      parse(ParameterHandler &prm);
    };
  } // namespace triaxial
} // namespace rockcut

#endif
