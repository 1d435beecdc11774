// Assembly of the residual and the consistent tangent of the rock's
// quasi-static equilibrium with plasticity and confining pressure.
#ifndef rockcut_solver_mechanics_assembler_h
#define rockcut_solver_mechanics_assembler_h

#include <deal.II/fe/fe_values.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <rockcut/contact/contact_law.h>
#include <rockcut/geometry/exposed_surface.h>
#include <rockcut/material/rock_law.h>
#include <rockcut/solver/fe_model.h>
#include <rockcut/solver/mean_dilatation.h>

#include <set>
#include <unordered_map>
#include <vector>

namespace rockcut
{
  namespace solver
  {
    using namespace dealii;

    /** Counts over the quadrature points of the last assembly (all ranks). */
    struct PlasticityStatistics
    {
      /** Points on the cone or at the apex. */
      unsigned int n_plastic = 0;
      /** Points at the apex. */
      unsigned int n_apex = 0;
      /** Largest yield function over yield stress (should be <= ~0). */
      double max_relative_yield = -1;
    };

    /**
     * Assembles r(u) = f_int(u) - f_ext and its consistent tangent for
     *   f_int = int sigma(u) : eps(v) dV,   sigma = sigma_0 + C:(eps - eps_p),
     *   f_ext = int_{pressure faces} (-p n) . v dA,
     * in plane strain (2D) or 3D. The material is evaluated from the
     * committed history, so assembling at any iterate is side-effect free
     * apart from the trial history it records.
     */
    template <int dim>
    class MechanicsAssembler
    {
    public:
      /**
       * Set up for a model, a constitutive law and the loads.
       * @p apex_stiffness is the fraction of the elastic stiffness added to
       * the tangent of points returned to the apex.
       */
      MechanicsAssembler(
        FEModel<dim>                       &model,
        const material::RockLaw            &law,
        const SymmetricTensor<2, 3>        &initial_stress,
        const double                        pressure,
        const std::set<types::boundary_id> &pressure_boundaries,
        const double                        apex_stiffness);

      /**
       * Assemble the uncondensed residual at @p displacement (ghosted) into
       * @p residual (owned); keep the cell residuals for
       * condense_residual() and record the trial history.
       */
      void
      assemble_residual(const TrilinosWrappers::MPI::Vector &displacement,
                        const double                         pressure_factor,
                        TrilinosWrappers::MPI::Vector       &residual);

      /**
       * Condense the cell residuals of the last assemble_residual() with
       * @p constraints (their homogeneous part) into @p condensed: the
       * residual of the free directions.
       */
      void
      condense_residual(const AffineConstraints<double> &constraints,
                        TrilinosWrappers::MPI::Vector   &condensed) const;

      /**
       * Assemble the tangent and the right-hand side -r of the Newton
       * system at @p displacement with @p constraints (including the
       * inhomogeneous contact constraints on the update).
       */
      void
      assemble_system(const TrilinosWrappers::MPI::Vector &displacement,
                      const double                         pressure_factor,
                      const AffineConstraints<double>     &constraints,
                      TrilinosWrappers::SparseMatrix      &matrix,
                      TrilinosWrappers::MPI::Vector       &rhs);

      /** Set the time increment of the current load step, in s. */
      void
      set_time_increment(const double dt)
      {
        time_increment = dt;
      }

      /**
       * Use the cell's mean volumetric strain at every point (B-bar,
       * MeanDilatation) or the pointwise one.
       */
      void
      use_mean_dilatation(const bool on)
      {
        mean_dilatation = on;
      }

      /**
       * External nodal forces (dof, N) that the condensed residual and the
       * Newton right-hand side include, e.g. the friction of slipping
       * contact nodes. Each rank gives the loads of the nodes it owns.
       */
      void
      set_nodal_loads(
        const std::vector<std::pair<types::global_dof_index, double>> &loads)
      {
        nodal_loads = loads;
      }

      /**
       * Add @p factor times @p offset (owned entries, N) to the residual:
       * assemble_residual() subtracts it from its result, and the condensed
       * residual and the Newton right-hand side see it as the external
       * nodal forces factor * offset. It turns the residual r(u) into
       * r(u) - factor * offset, the homotopy that releases the forces of
       * removed cells gradually (factor from 1 to 0). Factor 0 or an empty
       * call removes it.
       */
      void
      set_release_load(const TrilinosWrappers::MPI::Vector &offset,
                       const double                         factor);

      /** Remove the release load of set_release_load(). */
      void
      clear_release_load()
      {
        release_loads.clear();
        release_factor = 0;
      }

      /** The time increment of the current load step, in s. */
      double
      get_time_increment() const
      {
        return time_increment;
      }

      /**
       * Replace the equations of slipping contact nodes by
       * r - mu (n . r + o) s = 0 (consistent friction, o the row's
       * normal_offset) in the condensed residual and in the Newton system,
       * tangent included. Each rank gives the rows of every node its cells
       * touch (owned and ghost nodes).
       */
      void
      set_friction_rows(const std::vector<contact::FrictionRow<dim>> &rows);

      /**
       * The nodal forces of the confining pressure (N) of the last
       * assemble_residual(): the pressure part of f_ext, p times the
       * pressure factor on the original free faces and on the faces of
       * vented eroded cells, zero at nodes whose faces carry no pressure.
       * Owned and ghost entries.
       */
      const TrilinosWrappers::MPI::Vector &
      confining_load() const
      {
        return pressure_load;
      }

      /** Statistics of the last assembly, summed over ranks. */
      PlasticityStatistics
      statistics() const;

    private:
      /**
       * Residual (and, if @p matrix is not null, tangent) of one cell; the
       * trial history of its points is updated.
       */
      void
      assemble_cell(const typename DoFHandler<dim>::active_cell_iterator &cell,
                    const TrilinosWrappers::MPI::Vector &displacement,
                    const double                         pressure_factor,
                    Vector<double>                      &cell_residual,
                    FullMatrix<double>                  *cell_matrix);

      /**
       * Subtract the confining pressure's load on @p cell's pressurised
       * faces from @p cell_residual and keep it in cell_pressure_load.
       */
      void
      add_pressure_load(
        const typename DoFHandler<dim>::active_cell_iterator &cell,
        const double                                          pressure_factor,
        Vector<double>                                       &cell_residual);

      FEModel<dim>            &model;
      const material::RockLaw &law;
      SymmetricTensor<2, 3>    initial_stress;
      double                   pressure;
      /** Where the confining pressure acts (free and exposed faces). */
      geometry::ExposedSurface<dim> pressure_surface;
      double                        apex_stiffness;
      double                        time_increment = 0;
      FEValues<dim>                 values;
      /** Whether the volumetric strain is the cell's mean (B-bar). */
      bool                 mean_dilatation = false;
      MeanDilatation<dim>  dilatation;
      FEFaceValues<dim>    face_values;
      FESubfaceValues<dim> subface_values;

      /** Store a point's response in its history and the statistics. */
      void
      record_point(PointHistory                     &point,
                   const material::MaterialResponse &response);

      /** Face values on a whole face or on one of its subfaces. */
      const FEValuesBase<dim> &
      reinit_face(const typename DoFHandler<dim>::active_cell_iterator &cell,
                  const unsigned int                                    face_no,
                  const unsigned int                                    part);

      /** The pressure load of the last cell assembled. */
      Vector<double> cell_pressure_load;
      /** The pressure load of the last residual: owned, and ghosted. */
      TrilinosWrappers::MPI::Vector owned_pressure_load, pressure_load;

      std::vector<Vector<double>>                             cell_residuals;
      std::vector<std::vector<types::global_dof_index>>       cell_dofs;
      PlasticityStatistics                                    local_statistics;
      std::vector<std::pair<types::global_dof_index, double>> nodal_loads;
      /** Owned nonzero entries of the release load's offset, N. */
      std::vector<std::pair<types::global_dof_index, double>> release_loads;
      /** The factor of the release load. */
      double release_factor = 0;

      std::vector<contact::FrictionRow<dim>> friction_rows;
      /** Dof -> (friction row, component). */
      std::unordered_map<types::global_dof_index,
                         std::pair<unsigned int, unsigned int>>
        friction_dofs;

      /**
       * Apply the friction rows to a cell's residual and (if not null)
       * matrix with the cell's @p dofs: row(node, d) -= mu s_d sum_e n_e
       * row(node, e), a linear combination of the cell's rows, so that the
       * sum over cells gives the combination of the global rows.
       */
      void
      apply_friction_rows(const std::vector<types::global_dof_index> &dofs,
                          Vector<double>     &cell_vector,
                          FullMatrix<double> *cell_matrix) const;

      /**
       * Add sign times the nodal loads, the release load and the constant
       * part of the friction rows to @p vector through constraints.
       */
      void
      add_nodal_loads(const AffineConstraints<double> &constraints,
                      const double                     sign,
                      TrilinosWrappers::MPI::Vector   &vector) const;
    };
  } // namespace solver
} // namespace rockcut

#endif
