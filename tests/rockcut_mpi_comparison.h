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

  /** Largest difference of the eroded volume over the steps, relative. */
  inline double
  largest_volume_difference(const rockcut::solver::RunResult &a,
                            const rockcut::solver::RunResult &b)
  {
    double scale = 0, difference = 0;
    for (unsigned int k = 0; k < a.steps.size(); ++k)
      {
        scale      = std::max(scale, std::abs(a.steps[k].eroded_volume));
        difference = std::max(difference,
                              std::abs(a.steps[k].eroded_volume -
                                       b.steps[k].eroded_volume));
      }
    return scale > 0 ? difference / scale : difference;
  }

  /**
   * Run @p parameters on 2 ranks and on 1 and check that the forces agree
   * to @p force_bound relative (and, if the cut erodes, the eroded volumes
   * to 1e-9). The measured differences go to stderr, not into the log.
   */
  inline void
  compare_on_ranks(Log                          &log,
                   const std::string            &name,
                   const rockcut::RunParameters &parameters,
                   const double                  force_bound)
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
            if (!serial.steps.empty() && serial.steps.back().eroded_volume > 0)
              log.check_below(name + ": same eroded volume at every step "
                                     "(rel. 1e-9)",
                              largest_volume_difference(serial, parallel),
                              1e-9);
          }
      }
    MPI_Barrier(MPI_COMM_WORLD);
  }
} // namespace rockcut_tests

#endif
