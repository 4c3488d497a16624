// `mpirun -n N hebbsim sweep ...`: rank 0 coordinates (and runs children too), every other
// rank runs the children it is handed. Built only when MPI was found (HEBBSIM_WITH_MPI).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sweep.hpp"

namespace hebbsim::cli {

struct MpiSettings {
  double heartbeat_s = 2;  // every rank tells the others it is alive this often
  double timeout_s = 60;   // a rank silent this long is given up, its runs queued again
};

// Runs the sweep over every rank. On rank 0 returns the runs not finished (as coordinate()
// does); on the others nullopt.
std::optional<std::vector<std::string>> run_sweep_mpi(const SweepSpec& spec,
                                                      const std::vector<PlannedRun>& plan,
                                                      const SweepOptions& options,
                                                      const MpiSettings& settings);

}  // namespace hebbsim::cli
