// The confining pressure of the explicit engine: a follower load on the
// current configuration of the exposed faces.
#ifndef rockcut_explicit_pressure_load_h
#define rockcut_explicit_pressure_load_h

#include <rockcut/explicit/dof_layout.h>
#include <rockcut/geometry/exposed_surface.h>

#include <set>
#include <vector>

namespace rockcut
{
  namespace explicit_dynamics
  {
    /**
     * The nodal forces f_a = -p int N_a n da of the pressure p on the
     * exposed surface (the pressure boundaries and the faces erosion has
     * exposed) in the current configuration: with Nanson's formula n da =
     * J F^-T N dA from the reference face data (shape values, the cell's
     * reference gradients and N dA at the face quadrature points of each
     * owned exposed face or subface). rebuild() collects the faces anew
     * after a removal.
     */
    template <int dim>
    class PressureLoad
    {
    public:
      /** The pressure @p pressure (Pa) on @p boundaries of @p model. */
      PressureLoad(const solver::FEModel<dim>         &model,
                   const DofLayout<dim>               &layout,
                   const std::set<types::boundary_id> &boundaries,
                   const double                        pressure);

      /** Collect the exposed faces of the surviving owned cells. */
      void
      rebuild();

      /**
       * Add the forces at displacement @p u (ghosted) times @p factor to
       * @p force (local entries, not compressed); returns the work of the
       * pressure over the increment @p du, -p int du . n da on the midpoint
       * configuration (owned faces, times the factor), J.
       */
      double
      apply(const VectorType &u,
            const VectorType &du,
            const double      factor,
            VectorType       &force) const;

      /** The full pressure, Pa (apply() scales it by its factor). */
      double
      full_pressure() const
      {
        return pressure;
      }

      /** Number of exposed faces (or subfaces) held on this rank. */
      unsigned int
      n_faces() const
      {
        return faces.size();
      }

    private:
      /** One exposed face or subface of an owned cell. */
      struct Face
      {
        std::vector<unsigned int> dofs;
        /** Per quadrature point and node: N_a. */
        std::vector<double> values;
        /** Per quadrature point and node: the reference gradient of N_a. */
        std::vector<Tensor<1, dim>> gradients;
        /** Per quadrature point: N dA on the reference face. */
        std::vector<Tensor<1, dim>> area;
      };

      /** Add the face data of @p values (reinit on a face) for @p cell. */
      void
      add_face(const typename DoFHandler<dim>::active_cell_iterator &cell,
               const FEValuesBase<dim>                              &values);

      const solver::FEModel<dim>   &model;
      const DofLayout<dim>         &layout;
      geometry::ExposedSurface<dim> surface;
      double                        pressure;
      std::vector<Face>             faces;
    };
  } // namespace explicit_dynamics
} // namespace rockcut

#endif
