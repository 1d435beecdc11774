// The energy bookkeeping of an explicit run and energy.csv.
#ifndef rockcut_explicit_energy_balance_h
#define rockcut_explicit_energy_balance_h

#include <deal.II/base/mpi.h>

#include <fstream>
#include <string>

namespace rockcut
{
  namespace explicit_dynamics
  {
    /**
     * The energies of an explicit run since its start, J (in 2D per unit
     * width until scaled()): the work put in by the obstacle and by the
     * confining pressure (and the kinetic energy that mass scaling adds
     * when it raises a moving cell's mass), and where it went: kinetic,
     * internal (the stress work int sigma : d eps of every cell, minus the
     * elastic energy that eroded cells held when they were removed),
     * bulk viscosity and mass damping, friction, the penalty springs, and
     * what erosion removed (the elastic energy of the removed cells, the
     * energy of the penalty springs their removal released, and the
     * kinetic energy of their mass); removed_springs also holds the energy
     * a corner spring releases when its stiffness falls.
     */
    struct EnergyBalance
    {
      double cutter_work       = 0;
      double pressure_work     = 0;
      double mass_scaling_work = 0;
      double kinetic           = 0;
      double internal_work     = 0;
      double elastic           = 0;
      double viscous           = 0;
      double damping           = 0;
      double friction          = 0;
      double contact_springs   = 0;
      double removed_elastic   = 0;
      double removed_springs   = 0;
      double removed_kinetic   = 0;
      /**
       * The part of the damping work done on the running mean of the
       * velocities (the drag on the slow motion; 0 without damping):
       * a split of 'damping', not a term of the balance.
       */
      double damping_drift = 0;

      /** The external work: obstacle, pressure and mass scaling. */
      double
      external() const
      {
        return cutter_work + pressure_work + mass_scaling_work;
      }

      /** The internal energy reported: internal_work - removed_elastic. */
      double
      internal() const
      {
        return internal_work - removed_elastic;
      }

      /** The energy removed with eroded cells. */
      double
      removed() const
      {
        return removed_elastic + removed_springs + removed_kinetic;
      }

      /** Everything the external work went into. */
      double
      accounted() const
      {
        return kinetic + internal() + viscous + damping + friction +
               contact_springs + removed();
      }

      /**
       * The imbalance |external - accounted| over the external work (NaN
       * while no external work has been done).
       */
      double
      error() const;

      /** Every term times @p factor (the sample width in 2D). */
      EnergyBalance
      scaled(const double factor) const;

      /** The sum over the ranks of @p comm of every term. */
      EnergyBalance
      sum(const MPI_Comm comm) const;
    };

    /** energy.csv: one row per output step. */
    class EnergyFile
    {
    public:
      /** Open @p filename and write the header (with units). */
      explicit EnergyFile(const std::string &filename);

      /** Append the row of step @p step at time @p time (s). */
      void
      write(const unsigned int   step,
            const double         time,
            const double         load_parameter,
            const EnergyBalance &energy);

    private:
      std::ofstream out;
    };
  } // namespace explicit_dynamics
} // namespace rockcut

#endif
