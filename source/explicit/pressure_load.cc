#include <deal.II/fe/fe_values.h>

#include <rockcut/explicit/pressure_load.h>

namespace rockcut
{
  namespace explicit_dynamics
  {
    template <int dim>
    PressureLoad<dim>::PressureLoad(
      const solver::FEModel<dim>         &model,
      const DofLayout<dim>               &layout,
      const std::set<types::boundary_id> &boundaries,
      const double                        pressure)
      : model(model)
      , layout(layout)
      , surface(boundaries)
      , pressure(pressure)
    {
      surface.set_eroded_flags(&model.eroded);
      rebuild();
    }

    template <int dim>
    void
    PressureLoad<dim>::add_face(
      const typename DoFHandler<dim>::active_cell_iterator &cell,
      const FEValuesBase<dim>                              &values)
    {
      const unsigned int nodes = layout.nodes_per_cell;
      Face               face;
      face.dofs = layout.local_indices(cell);
      face.values.assign(values.n_quadrature_points * nodes, 0.0);
      face.gradients.resize(values.n_quadrature_points * nodes);
      for (unsigned int q = 0; q < values.n_quadrature_points; ++q)
        {
          face.area.push_back(values.normal_vector(q) * values.JxW(q));
          for (unsigned int i = 0; i < layout.dofs_per_cell; ++i)
            if (layout.component_of_dof[i] == 0)
              {
                const unsigned int a = layout.node_of_dof[i];
                face.values[q * nodes + a] =
                  values.shape_value_component(i, q, 0);
                face.gradients[q * nodes + a] =
                  values.shape_grad_component(i, q, 0);
              }
        }
      faces.push_back(std::move(face));
    }

    template <int dim>
    void
    PressureLoad<dim>::rebuild()
    {
      faces.clear();
      if (pressure == 0)
        return;
      const UpdateFlags flags = update_values | update_gradients |
                                update_normal_vectors | update_JxW_values;
      FEFaceValues<dim>    face_values(model.mapping,
                                    model.fe,
                                    model.face_quadrature,
                                    flags);
      FESubfaceValues<dim> subface_values(model.mapping,
                                          model.fe,
                                          model.face_quadrature,
                                          flags);
      for (const auto &cell : layout.cells())
        for (const unsigned int f : cell->face_indices())
          for (const unsigned int part : surface.exposed_parts(cell, f))
            if (part == geometry::ExposedSurface<dim>::whole_face)
              {
                face_values.reinit(cell, f);
                add_face(cell, face_values);
              }
            else
              {
                subface_values.reinit(cell, f, part);
                add_face(cell, subface_values);
              }
    }

    template <int dim>
    double
    PressureLoad<dim>::apply(const VectorType &u,
                             const VectorType &du,
                             const double      factor,
                             VectorType       &force) const
    {
      const unsigned int          nodes = layout.nodes_per_cell;
      const unsigned int          n     = layout.dofs_per_cell;
      const double                p     = pressure * factor;
      std::vector<Tensor<1, dim>> ue(nodes), due(nodes), fa(nodes);
      std::vector<double>         fe(n);
      double                      work = 0;
      for (const Face &face : faces)
        {
          for (unsigned int i = 0; i < n; ++i)
            {
              const unsigned int a = layout.node_of_dof[i];
              const unsigned int d = layout.component_of_dof[i];
              ue[a][d]             = u.local_element(face.dofs[i]);
              due[a][d]            = du.local_element(face.dofs[i]);
              fa[a]                = Tensor<1, dim>();
            }
          for (unsigned int q = 0; q < face.area.size(); ++q)
            {
              Tensor<2, dim> F = unit_symmetric_tensor<dim>(), H;
              Tensor<1, dim> du_q;
              for (unsigned int a = 0; a < nodes; ++a)
                {
                  F += outer_product(ue[a], face.gradients[q * nodes + a]);
                  H += outer_product(due[a], face.gradients[q * nodes + a]);
                  du_q += face.values[q * nodes + a] * due[a];
                }
              const Tensor<1, dim> n_da = cofactor(F) * face.area[q];
              const Tensor<1, dim> n_da_mid =
                cofactor(F - 0.5 * H) * face.area[q];
              work -= p * (du_q * n_da_mid);
              for (unsigned int a = 0; a < nodes; ++a)
                fa[a] -= p * face.values[q * nodes + a] * n_da;
            }
          for (unsigned int i = 0; i < n; ++i)
            fe[i] = fa[layout.node_of_dof[i]][layout.component_of_dof[i]];
          layout.distribute(fe.data(), face.dofs.data(), n, force);
        }
      return work;
    }

    template class PressureLoad<2>;
    template class PressureLoad<3>;
  } // namespace explicit_dynamics
} // namespace rockcut
