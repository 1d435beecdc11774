// The crushed rock of the cells that erosion removes, kept as rigid discs
// that press on the cutter, on the rock's exposed faces and on each other.
#ifndef rockcut_explicit_crushed_particles_h
#define rockcut_explicit_crushed_particles_h

#include <deal.II/base/bounding_box.h>

#include <rockcut/explicit/cutter_parts.h>
#include <rockcut/explicit/dof_layout.h>
#include <rockcut/geometry/exposed_surface.h>
#include <rockcut/geometry/obstacle.h>
#include <rockcut/solver/fe_model.h>

#include <array>
#include <cstdint>
#include <map>
#include <set>
#include <tuple>
#include <vector>

namespace rockcut
{
  namespace explicit_dynamics
  {
    /** The values that set the particles' contacts. */
    struct ParticleContactParameters
    {
      /**
       * The springs' stiffness f as a fraction of m/dt^2 (m the smaller
       * mass of the pair; twice that against the rigid cutter).
       */
      double stiffness = 0.125;
      /** The normal dashpot as a fraction of its critical value. */
      double damping_ratio = 0.3;
      /** Friction coefficient against the cutter. */
      double cutter_friction = 0.4;
      /** Friction coefficient against the rock and between particles. */
      double rock_friction = 0.6;
      /**
       * The height y above which a particle is debris that has left the
       * groove, m (the original surface is y = 0).
       */
      double escape_height = 0;
      /**
       * Whether the mud pressure set by CrushedParticles::set_mud_pressure()
       * presses the crushed layer together and onto the rock and the
       * cutter (the seal of each contact, CrushedParticles).
       */
      bool mud_pressure = false;
      /**
       * The disc's area as a fraction of its cell's current area (0: the
       * largest disc inside the cell, which starts without overlap).
       */
      double area_fraction = 0;
    };

    /** What the particles did in one force evaluation (all ranks). */
    template <int dim>
    struct ParticleTotals
    {
      /** The cutter's force on the particles (N/m in 2D). */
      Tensor<1, dim> cutter_force;
      /** Its dissipative part (dashpot and friction). */
      Tensor<1, dim> cutter_dissipative_force;
      /** The cutter's force split by cutter part (with a part sorter). */
      CutterPartForces<dim> cutter_parts;
      /** Particles touching the cutter. */
      unsigned int n_cutter_contacts = 0;
      /**
       * Face contacts of this rank with the disc's centre on the face's
       * inner side: the disc has gone through the face (should stay 0).
       */
      unsigned int n_through_faces = 0;
      /**
       * Energy of the normal and stick springs and the seals' potential
       * (at most 0: minus the mud's work on the layer), J (J/m in 2D).
       */
      double spring_energy = 0;
      /** The seals' potential alone, J (J/m in 2D). */
      double seal_energy = 0;
      /**
       * Energy dissipated by slip on this rank this evaluation: the stick
       * springs' energy lost returning to Coulomb's cone or with their
       * contact, J (J/m in 2D).
       */
      double slip_dissipation = 0;
    };

    /**
     * Crushed rock as particles (2D, Q1 cells). A cell that fails by a
     * crack or by the mesh controls is not lost: its mass m (mass-scaled,
     * as its nodes carried it) becomes a rigid disc at its current
     * centroid with its mean nodal velocity and the radius r of the largest
     * disc about the centroid inside the cell (and outside the cutter), so
     * that it starts clear of the rock and the cutter; every contact of a
     * new disc (with a disc already there, or any contact of a disc of
     * ParticleContactParameters::area_fraction) starts unloaded at the
     * overlap it has, as does a rock contact a removal exposes under a
     * disc (rebuild()). Cells of loose fragments leave as
     * before. A particle is a rigid, non-rotating disc (its rotation is
     * locked: the interlocking of angular grains) integrated with the
     * same central differences and step as the nodes.
     *
     * Contacts are penalty springs on the overlap delta with a normal
     * dashpot and Coulomb friction by a stick spring on the tangential slip
     * xi since the contact began (Cundall and Strack 1979), returned to the
     * cone where it exceeds it:
     *   f_n = max(0, k delta - c v_n),  c = 2 zeta sqrt(k m_eff),
     *   f_t = -k xi,  |f_t| <= mu f_n,
     * k = f m/dt^2 with m the smaller mass of the pair (a face's smaller
     * positive nodal mass at the last rebuild), 2 f m/dt^2 against the
     * rigid cutter; dt the target step of the mass scaling (or the step).
     * A disc with n contacts then has omega dt <= sqrt(n f) (the cutter's
     * counting twice), which with f = 1/8 stays below the limit 2
     * (sqrt(1 + zeta^2) - zeta) of the dashpot's central differences
     * (1.49 at zeta = 0.3) up to 17 contacts; a face node carries up to
     * four discs, half a node spring (ExplicitDynamics::step_factor()).
     * - Against the cutter: the obstacle's exact signed distance minus r,
     *   friction coefficient the cutter's.
     * - Against the rock: the exposed faces of the surviving cells near the
     *   search box. Inside a face (its foot point between the vertices) the
     *   overlap is r minus the distance to the face; a vertex the particle
     *   is nearest to, and whose faces it does not touch inside, acts once
     *   as a point. The overlap is continuous as a disc moves along the
     *   surface, so the springs are conservative. The reaction goes to
     *   the face's nodes with the linear shape functions. Friction
     *   coefficient: tan of the rock's residual friction angle.
     * - Between particles: discs, the same friction.
     *
     * With the mud pressure on (ParticleContactParameters::mud_pressure),
     * the crushed layer is taken as sealed against the mud, as a crushed
     * layer of low permeability is over the time of a cut (Detournay and
     * Atkinson 2000): the mud pressure p acts on the layer's outer surface
     * and the grains carry it as an effective stress. Each contact then
     * carries a seal, an attraction along the normal of
     *   s = min(p w, 2 k delta),
     * which reaches p w at half the overlap k delta = p w at which the
     * spring balances it; it depends on the overlap alone, so it is
     * conservative (potential -k delta^2, then -k d^2 - p w (delta - d)
     * beyond d = p w/(2k), booked with the springs' energy) and it acts on
     * both parties, so that momentum is kept. The width w is the disc's
     * diameter against a face, a vertex or the cutter, and 2 r_min/sqrt(3)
     * between discs (the facet of a hexagonal packing's cells): a packed
     * layer then carries p onto the rock and has a mean effective stress
     * of p (derived). The rock under a sealed disc keeps its own pressure
     * load: there the spring's push and the seal's pull cancel at rest.
     * Friction sees the spring's force, which at rest carries the seal.
     * Every particle is taken as reached by the mud, as every eroded cell
     * is in the explicit pressure load.
     *
     * The particles are held by every rank alike. A rank computes the
     * contacts of its owned faces and owned vertices, rank 0 the cutter's
     * and the pairs'; the particle forces are summed over the ranks, so the
     * states stay identical. Each force's dissipative part (dashpot and
     * friction) is kept apart so that its work is booked over the step with
     * the half-step velocities on either side, as the damping's. A particle
     * leaves when it is farther than its radius from the cutter, every
     * face and every other particle (a loose grain), when its centre has
     * risen above the escape height (debris out of the groove: a plane-
     * strain cut has no side for it to leave by, and it would pile up on
     * the cutter without bound), or outside the search box.
     */
    template <int dim>
    class CrushedParticles
    {
    public:
      /** A particle: a rigid disc. */
      struct Particle
      {
        /** Position, m. */
        Point<dim> x;
        /** Velocity v^(n-1/2), m/s. */
        Tensor<1, dim> v;
        /** Mass (mass-scaled), kg (kg/m in 2D). */
        double mass = 0;
        /** Radius, m. */
        double radius = 0;
        /** Its number, in the order of creation (the same on every rank). */
        unsigned int id = 0;
        /** The force at the integer step and its dissipative part. */
        Tensor<1, dim> force, dissipative;
        /**
         * Whether it was made since the last force evaluation: its
         * contacts then start unloaded at the overlap they have.
         */
        bool fresh = false;
        /**
         * Its rest overlap against the rock, m: its rock contacts' springs
         * act on the overlap beyond it (0 but for a disc that started
         * overlapping the rock, or that a removal exposed rock faces
         * under; it only falls, to the deepest rock overlap of each
         * evaluation, but for such an exposure).
         */
        double rock_rest = 0;
      };

      /**
       * Particles of @p model's removed cells against the faces of the
       * surface @p boundaries and those erosion exposes near @p search_box.
       */
      CrushedParticles(const solver::FEModel<dim>         &model,
                       const DofLayout<dim>               &layout,
                       const std::set<types::boundary_id> &boundaries,
                       const BoundingBox<dim>             &search_box,
                       const ParticleContactParameters    &parameters);

      /**
       * Collect the exposed faces near the search box (after erosion) with
       * the nodal masses @p mass (owned and ghost entries) that set their
       * springs' stiffness until the next rebuild. The rock contacts the
       * next evaluation finds of the particles there now that were not
       * contacts before (faces or vertices a removal exposed under a disc)
       * start unloaded at the overlap they have: they raise the disc's
       * rest overlap to it.
       */
      void
      rebuild(const VectorType &mass);

      /**
       * Make a particle of owned cell @p cell (the vertex dofs
       * @p cell_dofs, [vertex][component]) of mass @p mass; returns its
       * kinetic energy (0 and no particle if its centroid is in the cutter
       * or the cell is inverted). Collective with add_created().
       */
      double
      create(const typename DoFHandler<dim>::active_cell_iterator &cell,
             const double                                          mass,
             const VectorType                                     &u,
             const VectorType                                     &v,
             const geometry::Obstacle<dim>                        &obstacle);

      /**
       * Add @p particle as it is (a restart, a test); call with the same
       * particle on every rank.
       */
      void
      insert(const Particle &particle);

      /**
       * Place particle @p i at @p x, its contacts' history kept (a test of
       * the contact law; call with the same values on every rank).
       */
      void
      set_position(const unsigned int i, const Point<dim> &x)
      {
        particles.at(i).x = x;
      }

      /**
       * Gather the particles created on every rank since the last call, in
       * rank order (collective); returns their number.
       */
      unsigned int
      add_created();

      /**
       * The contact forces at the displacement @p u, node velocities
       * @p v (owned and ghost entries), the cutter
       * moving at @p cutter_velocity, the stiffness step @p dt_k and the
       * step @p dt just taken (0: a re-evaluation of the same state, which
       * adds no slip): node forces into @p force and their dissipative part
       * into
       * @p dissipative (both before compress), the particles' own forces
       * summed over the ranks (collective).
       */
      ParticleTotals<dim>
      apply(const VectorType              &u,
            const VectorType              &v,
            const geometry::Obstacle<dim> &obstacle,
            const Tensor<1, dim>          &cutter_velocity,
            const double                   dt_k,
            const double                   dt,
            VectorType                    &force,
            VectorType                    &dissipative);

      /**
       * The velocity update over @p dt_mean and the position update over
       * @p dt; returns the work of the dissipative forces on the particles
       * over the step (J/m in 2D, at most 0).
       */
      double
      advance(const double dt_mean, const double dt);

      /**
       * The shadow kinetic energy 1/2 m v^(n-1/2) . v^(n+1/2) of the
       * particles over the coming step @p dt_mean.
       */
      double
      kinetic_energy(const double dt_mean) const;

      /**
       * Remove the loose particles and those outside the search box
       * (collective: the faces' vote is reduced over the ranks); returns
       * their kinetic and spring energy.
       */
      double
      remove_loose(const VectorType              &u,
                   const geometry::Obstacle<dim> &obstacle);

      /** The particles alive. */
      unsigned int
      n_particles() const
      {
        return particles.size();
      }

      /** The particles alive (the same on every rank). */
      const std::vector<Particle> &
      state() const
      {
        return particles;
      }

      /**
       * Split the cutter's force by cutter part with @p sorter (kept by
       * the caller; null: no split).
       */
      void
      set_part_sorter(const CutterPartSorter<dim> *sorter)
      {
        part_sorter = sorter;
      }
      /**
       * The mud pressure @p p (Pa) that the seals carry from now on (with
       * ParticleContactParameters::mud_pressure; the caller's ramp
       * included).
       */
      void
      set_mud_pressure(const double p)
      {
        mud_pressure = parameters.mud_pressure ? p : 0.0;
      }

      /** The particles made so far. */
      unsigned int
      n_created() const
      {
        return created;
      }

      /**
       * The discs' area over the current area of the cells they were made
       * of, summed over the particles made so far (0: none): the share of
       * the removed cells' area that the crushed layer keeps.
       */
      double
      area_fraction() const
      {
        return created_cell_area > 0 ? created_disc_area / created_cell_area :
                                       0.0;
      }

    private:
      /** An exposed face of a surviving local cell. */
      struct Face
      {
        /** Local dof indices of its vertices, [vertex][component]. */
        std::array<std::array<unsigned int, dim>, 2> dofs;
        /** Reference positions of its vertices. */
        std::array<Point<dim>, 2> vertices;
        /** The local dof indices and reference vertices of its cell. */
        std::array<std::array<unsigned int, dim>, 4> cell_dofs;
        std::array<Point<dim>, 4>                    cell_vertices;
        /** Whether its cell is owned (its forces are this rank's). */
        bool owned = false;
        /** Whether each vertex's dofs are owned (its point contact). */
        std::array<bool, 2> vertex_owned;
        /**
         * Each vertex's nodal mass at the rebuild (0 for a hanging one),
         * kg/m: a spring's stiffness then changes only where the faces do,
         * and that change is booked with them.
         */
        std::array<double, 2> vertex_mass;
      };

      /** The current face: its vertices a, b and outward normal. */
      struct FaceGeometry
      {
        Point<dim>     a, b;
        Tensor<1, dim> normal;
      };

      /**
       * A contact: its kind (0 cutter, 1 face, 2 vertex, 3 particle pair),
       * the particle's number and the other party (the face's vertex dofs,
       * the vertex dof, the other particle's number).
       */
      using ContactKey = std::tuple<unsigned int, unsigned int, std::uint64_t>;

      /** One contact force and its dissipative part. */
      struct PairForce
      {
        Tensor<1, dim> total, dissipative;
        double         spring_energy = 0;
      };

      /**
       * The force on a body at relative velocity @p w (it minus the
       * other) with overlap @p delta along @p n (towards it), stiffness
       * @p k, effective mass @p m_eff and friction @p mu, the stick spring
       * of contact @p key carried over the step, with the seal of width
       * @p seal_width (m); slip into @p totals. The spring acts on the
       * overlap beyond the rest overlap @p rest (key_rest(), or the
       * particle's rest against the rock).
       */
      PairForce
      pair_force(const double          delta,
                 const Tensor<1, dim> &n,
                 const Tensor<1, dim> &w,
                 const double          k,
                 const double          m_eff,
                 const double          mu,
                 const ContactKey     &key,
                 const double          seal_width,
                 const double          rest,
                 ParticleTotals<dim>  &totals);

      /**
       * The rest overlap of the pair or cutter contact @p key at the
       * overlap @p delta: its last one lowered to @p delta, or for a new
       * contact @p delta if a party is @p fresh, else 0.
       */
      double
      key_rest(const ContactKey &key,
               const double      delta,
               const bool        fresh) const;

      /**
       * The current geometry of every face at the displacement @p u, once
       * per evaluation (face_geometry), for all particles.
       */
      void
      update_face_geometry(const VectorType &u);

      /** The current geometry of @p face. */
      FaceGeometry
      geometry_of(const Face &face, const VectorType &u) const;

      /** A contact of a particle with a face or a vertex of the rock. */
      struct RockContact
      {
        /** The face, and the position s in [0, 1] of the contact on it. */
        const Face *face;
        double      s;
        /** The distance of the disc's centre, m, and the normal towards it. */
        double         distance;
        Tensor<1, dim> normal;
        /** The rock side's mass (the face's or the vertex's), kg/m. */
        double     mass;
        ContactKey key;
      };

      /**
       * One evaluation of the rock contacts: the displacement and the node
       * velocities (owned and ghost entries), the stiffness step, and where
       * the totals, the node forces and their dissipative parts go.
       */
      struct RockPass
      {
        const VectorType    &u;
        const VectorType    &v;
        const double         dt_k;
        ParticleTotals<dim> &totals;
        VectorType          &force;
        VectorType          &dissipative;
        /** Each particle's deepest rock overlap on this rank, m. */
        std::vector<double> &deepest;
        /**
         * Each particle's deepest overlap, on this rank, with the rock
         * contacts a removal exposed (0 outside the evaluation after a
         * rebuild), m.
         */
        std::vector<double> &exposed;
        /** The particle whose contacts are under way. */
        unsigned int index;
      };

      /**
       * Set each particle's rest overlap against the rock from its deepest
       * rock overlap @p deepest and its deepest overlap with contacts a
       * removal exposed @p exposed (this rank's; the maxima are taken over
       * the ranks, and @p deepest is overwritten).
       */
      void
      update_rock_rests(std::vector<double>       &deepest,
                        const std::vector<double> &exposed);

      /**
       * The force of contact @p c on particle @p p (into @p on, the
       * reactions into the pass's force and dissipative part).
       */
      void
      rock_contact(const Particle    &p,
                   const RockContact &c,
                   Particle          &on,
                   RockPass          &pass);

      /**
       * The point contacts of particle @p p with the vertices @p points
       * (face, end) that no face @p covered (their x dofs) already touches
       * inside, each vertex once.
       */
      void
      vertex_contacts(
        const Particle                                           &p,
        const std::vector<std::pair<unsigned int, unsigned int>> &points,
        const std::vector<unsigned int>                          &covered,
        Particle                                                 &on,
        RockPass                                                 &pass);

      /**
       * The contacts of particle @p i with this rank's faces: its force
       * into @p on_particle, the reactions into the pass's force and
       * dissipative part.
       */
      void
      face_contacts(const unsigned int i,
                    Particle          &on_particle,
                    RockPass          &pass);

      /** Rank 0's part: the cutter's and the pairs' forces. */
      void
      cutter_and_pair_contacts(const geometry::Obstacle<dim> &obstacle,
                               const Tensor<1, dim>          &cutter_velocity,
                               const double                   dt_k,
                               std::vector<Particle>         &on,
                               ParticleTotals<dim>           &totals);

      /** Add @p f at position @p s of @p face to the node vectors. */
      void
      push_face(const Face      &face,
                const double     s,
                const PairForce &f,
                VectorType      &force,
                VectorType      &dissipative) const;

      /** The velocity of position @p s of @p face. */
      Tensor<1, dim>
      face_velocity(const Face       &face,
                    const double      s,
                    const VectorType &v) const;

      /** The smaller positive vertex mass of @p face (0: none). */
      double
      face_mass(const Face &face) const;

      const solver::FEModel<dim>   &model;
      const DofLayout<dim>         &layout;
      geometry::ExposedSurface<dim> surface;
      BoundingBox<dim>              search_box;
      ParticleContactParameters     parameters;
      std::vector<Face>             faces;
      /** The faces' current geometry (update_face_geometry()). */
      std::vector<FaceGeometry> face_geometry;
      std::vector<Particle>     particles;
      /**
       * This rank's stick springs (slip xi and stiffness k) by contact,
       * and those of the evaluation under way.
       */
      const CutterPartSorter<dim> *part_sorter = nullptr;
      struct Spring
      {
        /** The stick spring's slip, m, and the stiffness, N/m^2 in 2D. */
        Tensor<1, dim> xi;
        double         k = 0;
        /** The rest overlap of the normal spring, m. */
        double rest = 0;
      };
      std::map<ContactKey, Spring> history, next_history;
      /** The mud pressure the seals carry, Pa (set_mud_pressure()). */
      double mud_pressure = 0;
      /** The step whose slip the evaluation under way adds, s. */
      double step = 0;
      /**
       * After a rebuild, until the next evaluation: the particles with an
       * id below it were there at the rebuild, and their new rock contacts
       * are the removal's exposure (rebuild()); 0 otherwise.
       */
      unsigned int exposed_ids = 0;
      /** Particles this rank made since the last add_created(). */
      std::vector<Particle> pending;
      /** Their cells' current areas, m^2. */
      std::vector<double> pending_cell_area;
      /** The areas of the discs made so far and of their cells, m^2. */
      double       created_disc_area = 0, created_cell_area = 0;
      unsigned int created = 0;
    };
  } // namespace explicit_dynamics
} // namespace rockcut

#endif
