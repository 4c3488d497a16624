// Writes the network's CSV logs: see network_log.hpp.
#include "network_log.hpp"

#include <filesystem>

#include "format.hpp"

namespace hebbsim::networks {

void NetworkLog::open(const std::string& dir_name, const NetworkParams& params,
                      const NetworkLayout& layout) {
  layout_ = &layout;
  delays_ = params.delays_s.size();
  const std::filesystem::path dir(dir_name);
  std::filesystem::create_directories(dir);
  rmse_csv_.open(dir / (params.file_prefix() + "prediction_rmse.csv"));
  rmse_csv_ << "phase,attempt,number,success,teacher_steps,learn_steps,learning,rmse\n";
  means_csv_.open(dir / (params.file_prefix() + "weight_means.csv"));
  means_csv_ << "time_s,learn_time_s,phase,attempt";
  for (double d : params.delays_s) means_csv_ << ",delay_" << number(d);
  if (!layout.hypotheses.empty()) means_csv_ << ",hypotheses";
  means_csv_ << "\n";
}

void NetworkLog::close() {
  rmse_csv_.close();
  means_csv_.close();
}

void NetworkLog::attempt_row(const AttemptInfo& attempt, bool success, long teacher_steps,
                             long learn_steps, const char* learning, double rmse) {
  rmse_csv_ << attempt.phase << "," << attempt.index << "," << attempt.number << ","
            << (success ? 1 : 0) << "," << teacher_steps << "," << learn_steps << "," << learning
            << "," << number(rmse) << "\n";
  rmse_csv_.flush();
}

void NetworkLog::means_row(double time_s, double learn_time_s, const AttemptInfo& attempt,
                           const std::vector<double>& block_sums, bool flush) {
  const NetworkLayout& l = *layout_;
  means_csv_ << number(time_s) << "," << number(learn_time_s) << "," << attempt.phase << ","
             << attempt.index;
  const double per_delay = static_cast<double>(l.block) * l.n_eff;
  for (std::size_t k = 0; k < delays_; ++k) means_csv_ << "," << number(block_sums[k] / per_delay);
  if (!l.hypotheses.empty())
    means_csv_ << ","
               << number(block_sums.back() /
                         (static_cast<double>(l.n_aff - l.hyp_offset) * l.n_eff));
  means_csv_ << "\n";
  if (flush) means_csv_.flush();
}

}  // namespace hebbsim::networks
