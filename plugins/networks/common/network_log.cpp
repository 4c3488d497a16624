// Writes the network's CSV logs: see network_log.hpp.
#include "network_log.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "format.hpp"

namespace hebbsim::networks {

void NetworkLog::open(const std::string& dir_name, const NetworkParams& params,
                      const NetworkLayout& layout) {
  layout_ = &layout;
  delays_ = params.delays_s.size();
  const std::filesystem::path dir(dir_name);
  std::filesystem::create_directories(dir);
  rmse_csv_ = AppendFile((dir / (params.file_prefix() + "prediction_rmse.csv")).string());
  rmse_csv_.add("phase,attempt,number,success,teacher_steps,learn_steps,learning,rmse\n");
  rmse_csv_.flush();
  std::ostringstream header;
  header << "time_s,learn_time_s,phase,attempt";
  for (double d : params.delays_s) header << ",delay_" << number(d);
  if (!layout.hypotheses.empty()) header << ",hypotheses";
  header << "\n";
  means_csv_ = AppendFile((dir / (params.file_prefix() + "weight_means.csv")).string());
  means_csv_.add(header.str());
  means_csv_.flush();
}

void NetworkLog::close() {
  rmse_csv_.flush();
  means_csv_.flush();
  rmse_csv_ = AppendFile();
  means_csv_ = AppendFile();
}

void NetworkLog::attempt_row(const AttemptInfo& attempt, bool success, long teacher_steps,
                             long learn_steps, const char* learning, double rmse) {
  std::ostringstream row;
  row << attempt.phase << "," << attempt.index << "," << attempt.number << "," << (success ? 1 : 0)
      << "," << teacher_steps << "," << learn_steps << "," << learning << "," << number(rmse)
      << "\n";
  rmse_csv_.add(row.str());
  rmse_csv_.flush();
  if (phases_.empty() || phases_.back().phase != attempt.phase)
    phases_.push_back({attempt.phase, 0, 0, {}});
  PhaseRows& p = phases_.back();
  ++p.attempts;
  p.committed += std::string(learning) == "committed";
  if (std::isfinite(rmse)) p.rmse.push_back(rmse);
}

void NetworkLog::means_row(double time_s, double learn_time_s, const AttemptInfo& attempt,
                           const std::vector<double>& block_sums, bool flush) {
  const NetworkLayout& l = *layout_;
  std::ostringstream row;
  row << number(time_s) << "," << number(learn_time_s) << "," << attempt.phase << ","
      << attempt.index;
  const double per_delay = static_cast<double>(l.block) * l.n_eff;
  std::vector<double> means;
  for (std::size_t k = 0; k < delays_; ++k) {
    means.push_back(block_sums[k] / per_delay);
    row << "," << number(means.back());
  }
  means_.emplace_back(learn_time_s, std::move(means));
  if (!l.hypotheses.empty())
    row << ","
        << number(block_sums.back() / (static_cast<double>(l.n_aff - l.hyp_offset) * l.n_eff));
  row << "\n";
  means_csv_.add(row.str());
  if (flush) means_csv_.flush();  // rows between attempt ends wait in memory
}

}  // namespace hebbsim::networks
