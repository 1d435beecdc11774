// Mohr-Coulomb plasticity in principal stresses: the exact return to a
// plane, an edge or the apex of the hexagonal pyramid, with a strength that
// hardens and softens with the plastic strain and the mean pressure.
#ifndef rockcut_material_mohr_coulomb_plasticity_h
#define rockcut_material_mohr_coulomb_plasticity_h

#include <rockcut/material/plasticity_model.h>
#include <rockcut/material/softening.h>

#include <array>

namespace rockcut
{
  namespace material
  {
    /** Principal stresses or strains, sorted s_1 >= s_2 >= s_3. */
    using Principal = std::array<double, 3>;

    /**
     * Non-associated Mohr-Coulomb plasticity (tension positive, principal
     * stresses s_1 >= s_2 >= s_3) with the yield planes
     *   F_ij = (s_i - s_j) + (s_i + s_j) sin(phi) - sigma_c (1 - sin(phi)),
     * sigma_c = 2 c cos(phi)/(1 - sin(phi)) the uniaxial compressive
     * strength, and the plastic potential of the same form with the
     * dilation angle psi. The return mapping works in the principal axes of
     * the elastic trial stress (de Souza Neto, Peric & Owen 2008, ch. 8):
     * to the main plane F_13, to the compression edge (s_1 = s_2, triaxial
     * compression), to the extension edge (s_2 = s_3), or to the apex. On an
     * edge the difference of the two multipliers is fixed by the edge
     * condition, so every branch is one scalar equation in the total
     * multiplier, solved by a safeguarded Newton iteration with the
     * strength of the StrengthModel at the returned kappa and mean pressure
     * (so the softening and its pressure dependence are implicit). psi is
     * taken at the committed kappa. The hardening variable grows by
     * (1 - sin psi) times the total multiplier: the axial plastic strain of
     * a uniaxial or triaxial compression test. The strength in plane strain
     * is exactly Mohr-Coulomb's for every psi, since the out-of-plane stress
     * does not enter. No consistent tangent is returned where the point
     * yields: RockLaw differentiates the update numerically there.
     */
    class MohrCoulombPlasticity : public PlasticityModel
    {
    public:
      /**
       * Build from the elasticity, the strength model and the Duvaut-Lions
       * relaxation time (s, 0: rate independent).
       */
      MohrCoulombPlasticity(const IsotropicElasticity &elasticity,
                            const StrengthModel       &strength,
                            const double               relaxation_time = 0);

      MaterialResponse
      evaluate(const SymmetricTensor<2, 3> &strain,
               const MaterialPointState    &committed,
               const SymmetricTensor<2, 3> &initial_stress,
               const double                 time_increment = 0) const override;

      bool
      has_consistent_tangent() const override
      {
        return false;
      }

      double
      compressive_strength(const MaterialPointState &state) const override;

      const IsotropicElasticity &
      elasticity() const override
      {
        return elastic;
      }

      /** The strength model. */
      const StrengthModel &
      strength() const
      {
        return strength_model;
      }

      /**
       * The yield function of the main plane F_13 at the sorted principal
       * stresses @p s for the strength @p strength, Pa.
       */
      static double
      yield_function(const Principal &s, const Strength &strength);

    private:
      /** The result of a return in principal axes. */
      struct PrincipalReturn
      {
        Principal  stress{};
        Principal  plastic_strain_increment{};
        double     kappa = 0;
        Strength   strength;
        ReturnType type  = ReturnType::cone;
        bool       valid = true;
      };

      /** The inviscid return mapping. */
      MaterialResponse
      evaluate_inviscid(const SymmetricTensor<2, 3> &strain,
                        const MaterialPointState    &committed,
                        const SymmetricTensor<2, 3> &initial_stress) const;

      /** The return of the sorted trial stresses @p trial in principal axes. */
      PrincipalReturn
      principal_return(const Principal          &trial,
                       const MaterialPointState &committed) const;

      /**
       * The return to the main plane (@p edge 0), the compression edge (1)
       * or the extension edge (2).
       */
      PrincipalReturn
      return_to_planes(const Principal          &trial,
                       const MaterialPointState &committed,
                       const unsigned int        edge) const;

      /** The return to the apex. */
      PrincipalReturn
      return_to_apex(const Principal          &trial,
                     const MaterialPointState &committed) const;

      /** D n for a principal direction n: lambda tr(n) 1 + 2 G n. */
      Principal
      elastic_image(const Principal &n) const;

      /** D^-1 v for principal values v. */
      Principal
      compliance_image(const Principal &v) const;

      IsotropicElasticity elastic;
      StrengthModel       strength_model;
      double              eta;
    };
  } // namespace material
} // namespace rockcut

#endif
