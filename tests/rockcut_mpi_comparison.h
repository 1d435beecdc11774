// Runs of one parameter set on MPI_COMM_WORLD (2 ranks) and on rank 0
// alone, and the comparison of their force records, for the MPI
// consistency tests of both engines.
#ifndef rockcut_mpi_comparison_h
#define rockcut_mpi_comparison_h

#include <rockcut/parameters/run_parameters.h>
#include <rockcut/solver/simulator.h>

#include <iostream>
#include <sstream>
#include <string>

#include "rockcut_tests.h"

namespace rockcut_tests
{
  /** Largest force difference over the steps, relative to the largest. */
  inline double
  largest_force_difference(const rockcut::solver::RunResult &a,
                           const rockcut::solver::RunResult &b)
  {
    double scale = 0, difference = 0;
    for (unsigned int k = 0; k < a.steps.size(); ++k)
      {
        const auto &x = a.steps[k];
        const auto &y = b.steps[k];
        scale         = std::max(
          {scale, std::abs(x.cutting_force), std::abs(x.normal_force)});
        difference = std::max({difference,
                               std::abs(x.cutting_force - y.cutting_force),
                               std::abs(x.normal_force - y.normal_force),
                               std::abs(x.lateral_force - y.lateral_force)});
      }
    return difference / scale;
  }

  /**
   * Largest mismatch of the eroded volume of @p b against that of @p a,
   * relative to the largest volume, where b's volume at a record may lie
   * anywhere between a's volumes @p lag records before and after it. With
   * lag 0 it is the plain difference; lag 1 lets a cell whose failure
   * threshold is crossed within round-off go one record earlier or later,
   * while a different set of eroded cells still shows.
   */
  inline double
  largest_volume_difference(const rockcut::solver::RunResult &a,
                            const rockcut::solver::RunResult &b,
                            const unsigned int                lag = 0)
  {
    const unsigned int n     = a.steps.size();
    double             scale = 0, difference = 0;
    for (unsigned int k = 0; k < n; ++k)
      {
        double low = a.steps[k].eroded_volume, high = low;
        for (unsigned int j = (k >= lag ? k - lag : 0);
             j <= std::min(n - 1, k + lag);
             ++j)
          {
            low  = std::min(low, a.steps[j].eroded_volume);
            high = std::max(high, a.steps[j].eroded_volume);
          }
        const double v = b.steps[k].eroded_volume;
        scale          = std::max(scale, std::abs(a.steps[k].eroded_volume));
        difference     = std::max({difference, low - v, v - high});
      }
    return scale > 0 ? difference / scale : difference;
  }

  /**
   * Run @p parameters on 2 ranks and on 1 and check that the forces agree
   * to @p force_bound relative, and that the eroded volumes agree to 1e-9
   * (each record's volume allowed between the other run's volumes
   * @p volume_lag records before and after) or, if nothing erodes on 1
   * rank, that nothing erodes on 2; the log line says which. With
   * @p compare_volumes false only the forces, the steps and the dofs are
   * compared. The measured differences go to stderr, not into the log.
   */
  inline void
  compare_on_ranks(Log                          &log,
                   const std::string            &name,
                   const rockcut::RunParameters &parameters,
                   const double                  force_bound,
                   const unsigned int            volume_lag      = 0,
                   const bool                    compare_volumes = true)
  {
    using namespace rockcut;
    const solver::RunResult parallel =
      solver::run_simulation(parameters, MPI_COMM_WORLD, false);

    const unsigned int rank =
      dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD);
    MPI_Comm alone;
    MPI_Comm_split(MPI_COMM_WORLD, rank == 0 ? 0 : MPI_UNDEFINED, 0, &alone);
    if (rank == 0)
      {
        const solver::RunResult serial =
          solver::run_simulation(parameters, alone, false);
        MPI_Comm_free(&alone);
        log.check(name + ": same number of steps on 1 and 2 ranks",
                  serial.steps.size() == parallel.steps.size());
        log.check(name + ": same number of dofs",
                  serial.n_dofs == parallel.n_dofs);
        if (serial.steps.size() == parallel.steps.size())
          {
            std::ostringstream bound;
            bound << force_bound;
            const double forces = largest_force_difference(serial, parallel);
            std::cerr << name << ": largest relative force difference "
                      << forces << std::endl;
            log.check_below(name +
                              ": forces on 2 ranks = forces on 1 rank (rel. " +
                              bound.str() + ")",
                            forces,
                            force_bound);
            if (compare_volumes)
              {
                if (!serial.steps.empty() &&
                    serial.steps.back().eroded_volume > 0)
                  log.check_below(
                    name + ": same eroded volume at every step " +
                      (volume_lag > 0 ?
                         "(within " + std::to_string(volume_lag) +
                           " record, rel. 1e-9)" :
                         "(rel. 1e-9)"),
                    std::max(
                      largest_volume_difference(serial, parallel, volume_lag),
                      largest_volume_difference(parallel, serial, volume_lag)),
                    1e-9);
                else
                  log.check(name + ": nothing erodes on 1 rank, nor on 2",
                            parallel.steps.empty() ||
                              parallel.steps.back().eroded_volume == 0);
              }
          }
      }
    MPI_Barrier(MPI_COMM_WORLD);
  }
} // namespace rockcut_tests

#endif
