// The lumped (row-sum) mass of the explicit engine, with the selective
// mass scaling factors of its cells.
#ifndef rockcut_explicit_lumped_mass_h
#define rockcut_explicit_lumped_mass_h

#include <deal.II/base/bounding_box.h>

#include <rockcut/explicit/dof_layout.h>

#include <vector>

namespace rockcut
{
  namespace explicit_dynamics
  {
    /** Where mass scaling added mass (all ranks). */
    struct MassScalingReport
    {
      /** The mass of the surviving cells without scaling, kg (kg/m in 2D). */
      double physical_mass = 0;
      /** The mass added by scaling to the surviving cells, same unit. */
      double added_mass = 0;
      /** Cells with a scaling factor above 1. */
      unsigned int scaled_cells = 0;
      /** The largest scaling factor. */
      double largest_factor = 1;
      /** The target time step of the mass scaling, s (0: none). */
      double target_time_step = 0;
      /** The box around the centres of the scaled cells (if any). */
      BoundingBox<3> region;

      /** The added mass in percent of the physical mass. */
      double
      added_percent() const
      {
        return physical_mass > 0 ? 100 * added_mass / physical_mass : 0;
      }
    };

    /**
     * The row-sum lumped mass: each cell contributes m_a = rho s_e int N_a
     * dV (reference volume, so mass is conserved) to its nodes, s_e >= 1
     * its mass scaling factor; hanging nodes pass theirs to their masters.
     * Removed cells contribute nothing, so a node that only removed cells
     * touch has no mass and is left out of the update. For Lagrange Q_k
     * elements on affine cells the row sum equals the Gauss-Lobatto nodal
     * quadrature and is positive.
     */
    template <int dim>
    class LumpedMass
    {
    public:
      /** The cell masses of @p model with density @p density (kg/m^3). */
      LumpedMass(const solver::FEModel<dim> &model,
                 const DofLayout<dim>       &layout,
                 const double                density);

      /**
       * Assemble the nodal masses of the owned cells whose flag in
       * @p carries is set into @p mass (owned and ghost entries) and their
       * inverse into @p inverse (0 where a node has no mass).
       */
      void
      assemble(const std::vector<char> &carries,
               VectorType              &mass,
               VectorType              &inverse) const;

      /** The unscaled mass of node @p a of owned cell @p c. */
      double
      node_mass(const unsigned int c, const unsigned int a) const
      {
        return cell_node_mass[c * nodes_per_cell + a];
      }

      /** The scaling factor of owned cell @p c. */
      double
      scaling(const unsigned int c) const
      {
        return factor[c];
      }

      /** Raise the scaling factor of cell @p c to at least @p s. */
      bool
      raise_scaling(const unsigned int c, const double s);

      /** Where mass has been added, over the surviving cells (all ranks). */
      MassScalingReport
      report(const solver::FEModel<dim> &model) const;

      /** The density, kg/m^3. */
      double density;

    private:
      const DofLayout<dim> &layout;
      unsigned int          nodes_per_cell;
      std::vector<double>   cell_node_mass;
      std::vector<double>   factor;
    };
  } // namespace explicit_dynamics
} // namespace rockcut

#endif
