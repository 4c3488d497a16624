// The network's CSV logs in the output directory: prediction_rmse.csv (one row per
// attempt) and weight_means.csv (mean learning weight per delay block, paper Fig. 11-12).
// Both grow by whole rows (AppendFile): a full disk stops the run naming the file, and
// never leaves half a row.
#pragma once

#include <hebbsim/files.hpp>
#include <hebbsim/plugin.hpp>
#include <string>
#include <utility>
#include <vector>

#include "network_layout.hpp"
#include "network_params.hpp"

namespace hebbsim::networks {

class NetworkLog {
 public:
  // Creates `dir` and both files with their headers.
  void open(const std::string& dir, const NetworkParams& params, const NetworkLayout& layout);
  void close();

  // learning: "committed", "dropped" or "none".
  void attempt_row(const AttemptInfo& attempt, bool success, long teacher_steps, long learn_steps,
                   const char* learning, double rmse);
  // The means of the learning weights from the store's block sums; `flush` at attempt ends.
  void means_row(double time_s, double learn_time_s, const AttemptInfo& attempt,
                 const std::vector<double>& block_sums, bool flush);

  // What was logged, for the report: (learning time, mean per delay) rows, and per phase in
  // order its attempts, those committed and the RMSE of each.
  const std::vector<std::pair<double, std::vector<double>>>& means() const { return means_; }
  struct PhaseRows {
    std::string phase;
    int attempts = 0, committed = 0;
    std::vector<double> rmse;  // finite ones
  };
  const std::vector<PhaseRows>& phases() const { return phases_; }

 private:
  std::vector<std::pair<double, std::vector<double>>> means_;
  std::vector<PhaseRows> phases_;
  const NetworkLayout* layout_ = nullptr;
  std::size_t delays_ = 0;
  AppendFile rmse_csv_, means_csv_;
};

}  // namespace hebbsim::networks
