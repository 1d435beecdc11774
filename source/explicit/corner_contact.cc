#include <rockcut/explicit/corner_contact.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace rockcut
{
  namespace explicit_dynamics
  {
    namespace
    {
      /** Twice the signed area of the triangle (a, b, c). */
      template <int dim>
      double
      twice_area(const Point<dim> &a, const Point<dim> &b, const Point<dim> &c)
      {
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
      }

      /** Whether @p p lies in the triangle (a, b, c), either orientation. */
      template <int dim>
      bool
      in_triangle(const Point<dim> &p,
                  const Point<dim> &a,
                  const Point<dim> &b,
                  const Point<dim> &c)
      {
        const double d1 = twice_area(a, b, p), d2 = twice_area(b, c, p),
                     d3 = twice_area(c, a, p);
        return (d1 >= 0 && d2 >= 0 && d3 >= 0) ||
               (d1 <= 0 && d2 <= 0 && d3 <= 0);
      }

      /**
       * Whether @p p lies in the quadrilateral of deal.II's vertices
       * @p x (boundary loop 0, 1, 3, 2), also when it is not convex: of the
       * two splits into triangles the one along the inner diagonal covers
       * the smaller area.
       */
      template <int dim>
      bool
      in_quadrilateral(const Point<dim> &p, const std::array<Point<dim>, 4> &x)
      {
        const double split_03 = std::abs(twice_area(x[0], x[1], x[3])) +
                                std::abs(twice_area(x[0], x[3], x[2]));
        const double split_12 = std::abs(twice_area(x[0], x[1], x[2])) +
                                std::abs(twice_area(x[1], x[3], x[2]));
        if (split_03 <= split_12)
          return in_triangle(p, x[0], x[1], x[3]) ||
                 in_triangle(p, x[0], x[3], x[2]);
        return in_triangle(p, x[0], x[1], x[2]) ||
               in_triangle(p, x[1], x[3], x[2]);
      }
    } // namespace

    template <int dim>
    CornerContact<dim>::CornerContact(
      const solver::FEModel<dim>         &model,
      const DofLayout<dim>               &layout,
      const std::vector<Point<dim>>      &reference_corners,
      const std::set<types::boundary_id> &boundaries,
      const BoundingBox<dim>             &search_box,
      const double                        kappa)
      : model(model)
      , layout(layout)
      , reference(reference_corners)
      , surface(boundaries)
      , search_box(search_box)
      , kappa(kappa)
    {
      AssertThrow(dim == 2 && model.fe.degree == 1,
                  ExcMessage("corner contact needs 2D Q1 cells"));
      surface.set_eroded_flags(&model.eroded);
      state.resize(reference.size());
      rebuild();
    }

    template <int dim>
    void
    CornerContact<dim>::rebuild()
    {
      cells.clear();
      faces.clear();
      visit_surface_cells(
        model,
        layout,
        surface,
        search_box,
        [&](const auto &cell, const auto &dofs) {
          if (!cell->is_locally_owned())
            return;
          Cell entry;
          entry.dofs     = dofs;
          entry.diameter = cell->diameter();
          for (unsigned int v = 0; v < 4; ++v)
            entry.vertices[v] = cell->vertex(v);
          cells.push_back(entry);
        },
        [&](const auto &cell, const auto &dofs, const unsigned int f) {
          Face face;
          for (unsigned int i = 0; i < 2; ++i)
            {
              const unsigned int v =
                GeometryInfo<dim>::face_to_cell_vertices(f, i);
              face.dofs[i]     = dofs[v];
              face.vertices[i] = cell->vertex(v);
            }
          faces.push_back(face);
        });
      faces_changed = true;
    }

    template <int dim>
    typename CornerContact<dim>::SurfacePoint
    CornerContact<dim>::nearest_face(const Point<dim> &p,
                                     const VectorType &u) const
    {
      SurfacePoint best;
      best.distance = std::numeric_limits<double>::max();
      for (unsigned int k = 0; k < faces.size(); ++k)
        {
          const Point<dim> a =
            current_position<dim>(faces[k].vertices[0], faces[k].dofs[0], u);
          const Point<dim> b =
            current_position<dim>(faces[k].vertices[1], faces[k].dofs[1], u);
          const Tensor<1, dim> edge   = b - a;
          const double         length = edge.norm_square();
          const double         s =
            length > 0 ? std::min(1.0, std::max(0.0, (p - a) * edge / length)) :
                                 0.0;
          const Point<dim> q        = a + s * edge;
          const double     distance = p.distance(q);
          if (distance < best.distance)
            {
              best.face     = k;
              best.distance = distance;
              best.position = s;
              best.point    = q;
            }
        }
      return best;
    }

    template <int dim>
    double
    CornerContact<dim>::face_stiffness(const Face       &face,
                                       const VectorType &mass,
                                       const double      dt) const
    {
      // A hanging node has no mass of its own (its force goes to the
      // nodes it hangs on): the smaller positive mass decides.
      double m = std::numeric_limits<double>::max();
      for (unsigned int i = 0; i < 2; ++i)
        {
          const double m_i = mass.local_element(face.dofs[i][0]);
          if (m_i > 0)
            m = std::min(m, m_i);
        }
      return m < std::numeric_limits<double>::max() ?
               0.5 * kappa * m / (dt * dt) :
               0.0;
    }

    template <int dim>
    typename CornerContact<dim>::State
    CornerContact<dim>::next_state(const State        &previous,
                                   const SurfacePoint &hit,
                                   const double        k_face,
                                   CornerTotals<dim>  &totals) const
    {
      State next;
      next.active = State::in_contact;
      if (previous.active != State::in_contact)
        {
          // A corner that comes in from outside is as deep as one step
          // took it; one that was inside the rock already (buried, or
          // on faces a removal has just exposed) starts unstretched.
          if (!(k_face > 0))
            return State();
          next.stiffness = k_face;
          next.offset    = previous.active == State::buried || faces_changed ?
                             hit.distance :
                             0.0;
          next.stretch   = hit.distance - next.offset;
          return next;
        }
      next.offset  = faces_changed ?
                       std::max(0.0, hit.distance - previous.stretch) :
                       std::min(previous.offset, hit.distance);
      next.stretch = hit.distance - next.offset;
      next.stiffness =
        k_face > 0 ? std::min(previous.stiffness, k_face) : previous.stiffness;
      totals.released += 0.5 * (previous.stiffness - next.stiffness) *
                         next.stretch * next.stretch;
      return next;
    }

    template <int dim>
    void
    CornerContact<dim>::push_face(const Point<dim>   &p,
                                  const SurfacePoint &hit,
                                  const State        &state,
                                  CornerTotals<dim>  &totals,
                                  VectorType         &force) const
    {
      ++totals.n_active;
      if (!(state.stretch > 0) || !(hit.distance > 0))
        return;
      const Face          &face = faces[hit.face];
      const double         s    = hit.position;
      const Tensor<1, dim> f =
        (state.stiffness * state.stretch / hit.distance) * (p - hit.point);
      std::array<double, 2 * dim>       values;
      std::array<unsigned int, 2 * dim> dofs;
      for (unsigned int d = 0; d < dim; ++d)
        {
          values[d]       = (1 - s) * f[d];
          values[dim + d] = s * f[d];
          dofs[d]         = face.dofs[0][d];
          dofs[dim + d]   = face.dofs[1][d];
        }
      layout.distribute(values.data(), dofs.data(), 2 * dim, force);
      totals.force += f;
      totals.spring_energy +=
        0.5 * state.stiffness * state.stretch * state.stretch;
    }

    template <int dim>
    CornerTotals<dim>
    CornerContact<dim>::apply(const VectorType     &u,
                              const Tensor<1, dim> &translation,
                              const VectorType     &mass,
                              const double          dt,
                              const bool            measure_only,
                              VectorType           &force)
    {
      CornerTotals<dim> totals;
      BoundingBox<dim>  near = search_box;
      near.extend(1e-3 * search_box.side_length(0));
      // The new states of the corners this rank holds, 0 for the others.
      std::vector<double> local(4 * reference.size(), 0.0);
      for (unsigned int c = 0; c < reference.size(); ++c)
        {
          const Point<dim> p = reference[c] + translation;
          if (!near.point_inside(p))
            continue;
          for (const Cell &cell : cells)
            {
              std::array<Point<dim>, 4> x;
              for (unsigned int v = 0; v < 4; ++v)
                x[v] = current_position<dim>(cell.vertices[v], cell.dofs[v], u);
              if (!in_quadrilateral(p, x))
                continue;
              const SurfacePoint hit = nearest_face(p, u);
              if (hit.face < 0 || hit.distance > cell.diameter)
                {
                  ++totals.n_buried;
                  local[4 * c] = State::buried;
                }
              else
                {
                  totals.max_depth = std::max(totals.max_depth, hit.distance);
                  if (measure_only)
                    break;
                  const State next =
                    next_state(state[c],
                               hit,
                               face_stiffness(faces[hit.face], mass, dt),
                               totals);
                  if (next.active == State::in_contact)
                    push_face(p, hit, next, totals, force);
                  local[4 * c]     = next.active;
                  local[4 * c + 1] = next.stiffness;
                  local[4 * c + 2] = next.offset;
                  local[4 * c + 3] = next.stretch;
                }
              break;
            }
        }
      faces_changed = false;
      if (measure_only)
        return totals;
      // One rank holds a corner's cell; the others learn its state.
      std::vector<double> global(local.size());
      Utilities::MPI::max(local, model.comm, global);
      for (unsigned int c = 0; c < reference.size(); ++c)
        state[c] = State{global[4 * c],
                         global[4 * c + 1],
                         global[4 * c + 2],
                         global[4 * c + 3]};
      return totals;
    }

    template class CornerContact<2>;
    template class CornerContact<3>;
  } // namespace explicit_dynamics
} // namespace rockcut
