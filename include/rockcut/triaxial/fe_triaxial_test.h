#ifndef rockcut_triaxial_fe_triaxial_test_h
#define rockcut_triaxial_fe_triaxial_test_h

#include <deal.II/base/mpi.h>

#include <rockcut/material/rock_law.h>
#include <rockcut/parameters/run_parameters.h>
#include <rockcut/triaxial/triaxial_test.h>

namespace rockcut
{
  namespace triaxial
  {
    /**
     * Simulate one triaxial compression test on a 3D finite element cylinder
     * (axis x) with the cutting runs' assembler, material law and linear
     * solver:
     * - the specimen starts in equilibrium with the hydrostatic confinement
     *   (initial stress -p I, pressure p on the mantle);
     * - the base x = -L/2 is a frictionless platen (u_x = 0), with the axis
     *   node and one mantle node pinned against rigid motion;
     * - the top x = L/2 is shortened in equal increments of axial strain by a
     *   prescribed u_x, each increment solved by Newton's method with line
     *   search and halved on failure.
     *
     * The curve reports volume averages of strain, stress and damage,
     * compression positive, so it compares directly with the material-point
     * driver. With a homogeneous material state the FE solution is itself
     * homogeneous; cells of different size soften differently once damage
     * evolves, since the damage uses each cell's own length.
     *
     * Throws std::runtime_error naming the strain at which the Newton
     * iteration failed after the allowed halvings.
     */
    TriaxialCurve
    run_fe_triaxial_test(const RunParameters     &parameters,
                         const material::RockLaw &law,
                         const double             confinement,
                         const MPI_Comm           comm);
  } // namespace triaxial
} // namespace rockcut

#endif
