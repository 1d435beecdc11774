// Parameters of the cutter-rock contact.
#ifndef rockcut_contact_contact_parameters_h
#define rockcut_contact_contact_parameters_h

#include <deal.II/base/parameter_handler.h>

#include <set>

namespace rockcut
{
  namespace contact
  {
    using namespace dealii;

    /** Parameters of subsection "Contact". */
    struct ContactParameters
    {
      /** Boundary ids whose nodes may come into contact. */
      std::set<types::boundary_id> boundaries = {3};
      /** Factor c_N: the active-set constant is c_N E / h_min. */
      double active_set_factor = 1.0;
      /** Nodes farther than this from the obstacle's swept box are skipped. */
      double search_margin = 1e-3;
      /** Gap tolerance at active nodes, relative to the smallest cell. */
      double gap_tolerance = 1e-8;
      /** Coulomb friction coefficient (0: frictionless). */
      double friction_coefficient = 0;
      /** Newton iterations during which active nodes may be released. */
      unsigned int release_iterations = 1000;
      /** Newton iterations during which slipping nodes may stick. */
      unsigned int stick_iterations = 10;
      /**
       * Whether the friction of slipping nodes enters Newton's tangent
       * (consistent) or is a nodal load from the last residual (fixed point).
       */
      bool consistent_friction = false;
      /**
       * Whether the friction of an active node acts on the total normal
       * stress lambda + p where its faces carry the confining pressure p,
       * instead of on the contact pressure lambda (the excess over p).
       */
      bool friction_on_total_normal_stress = false;

      /** Declare the entries of subsection "Contact". */
      static void
      declare(ParameterHandler &prm);
      /** Read the entries of subsection "Contact". */
      void
      parse(ParameterHandler &prm);
    };
  } // namespace contact
} // namespace rockcut

#endif
