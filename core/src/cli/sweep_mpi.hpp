// `mpirun -n N hebbsim sweep ...`: rank 0 coordinates (and runs children too), every other
// rank runs the children it is handed. Built only when MPI was found (HEBBSIM_WITH_MPI).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sweep.hpp"

namespace hebbsim::cli {

struct MpiSettings {
  double heartbeat_s = 2;  // every rank tells the others it is alive this often
  double timeout_s = 60;   // a rank silent this long is given up, its runs queued again
};

// Runs the sweep over every rank. Rank 0 hands the runs not finished (as coordinate() returns
// them) to `report` before it talks to any rank again, and returns what `report` returns: when
// a rank dies, the launcher kills the rest a second after its SIGTERM. Other ranks return 0.
int run_sweep_mpi(const SweepSpec& spec, const std::vector<PlannedRun>& plan,
                  const SweepOptions& options, const MpiSettings& settings,
                  const std::function<int(const std::vector<std::string>& missing)>& report);

}  // namespace hebbsim::cli
