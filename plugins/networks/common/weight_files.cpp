// Saves and loads the weights files: see weight_files.hpp.
#include "weight_files.hpp"

#include <algorithm>
#include <filesystem>
#include <hebbsim/config.hpp>
#include <hebbsim/files.hpp>
#include <hebbsim/npy.hpp>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "sidecar.hpp"

namespace hebbsim::networks {

std::string WeightFiles::sidecar_json(const std::string& phase, long attempts_committed,
                                      double learn_time_s) const {
  const NetworkLayout& layout = *layout_;
  using nlohmann::json;
  json rows = json::array(), columns = json::array(), codes = json::array();
  auto add_rows = [&](const char* kind, const Population& p, double delay_s) {
    for (int n = 0; n < p.code.neurons(); ++n)
      rows.push_back({{"kind", kind},
                      {"signal", p.signal},
                      {"channel", p.channel},
                      {"neuron", n},
                      {"centre", p.code.centre(n)},
                      {"delay_s", delay_s}});
  };
  for (std::size_t k = 0; k < params_->delay_steps.size(); ++k)
    for (const Population& p : layout.sensors) add_rows("sensor", p, params_->delays_s[k]);
  for (const Population& p : layout.hypotheses) add_rows("hypothesis", p, 0.0);
  for (const Population& p : layout.joints)
    for (int n = 0; n < p.code.neurons(); ++n)
      columns.push_back({{"joint", p.channel}, {"neuron", n}, {"centre", p.code.centre(n)}});
  for (const auto* group : {&layout.sensors, &layout.hypotheses, &layout.joints})
    for (const Population& p : *group)
      codes.push_back({{"signal", p.signal},
                       {"channel", p.channel},
                       {"min", p.code.min()},
                       {"max", p.code.max()},
                       {"neurons", p.code.neurons()},
                       {"sigma", p.code.sigma()}});
  json doc = {
      {"format", "hebbsim.network_weights/1"},
      {"rule", rule_},
      {"phase", phase},
      {"dtype", "float32"},
      {"shape", {layout.n_aff, layout.n_eff}},
      {"layout",
       "W[row = afferent neuron j, column = efferent neuron i]; "
       "e_pred[i] = sum_j W[j][i] * u[j]"},
      {"delays_s", params_->delays_s},
      {"rate_hz", 1.0 / params_->dt},
      {"attempts_committed", attempts_committed},
      {"learn_time_s", learn_time_s},
      {"codes", codes},
      {"rows", rows},
      {"columns", columns},
  };
  return doc.dump(1);
}

void WeightFiles::save(const std::string& path, const WeightStore& store, const std::string& phase,
                       long attempts_committed, double learn_time_s) const {
  const int n_aff = layout_->n_aff, n_eff = layout_->n_eff;
  std::vector<float> unpadded(static_cast<std::size_t>(n_aff) * n_eff);
  for (std::size_t j = 0; j < static_cast<std::size_t>(n_aff); ++j)
    std::copy_n(store.committed().begin() + j * store.stride(), n_eff,
                unpadded.begin() + j * n_eff);
  write_npy(path, n_aff, n_eff, unpadded.data());
  const std::string sidecar = std::filesystem::path(path).replace_extension(".json").string();
  write_file_atomically(sidecar, sidecar_json(phase, attempts_committed, learn_time_s) + "\n");
}

void WeightFiles::load(const NpyMatrix& m, const std::string& path, WeightStore& store) const {
  const int n_aff = layout_->n_aff, n_eff = layout_->n_eff;
  if (m.rows != static_cast<std::size_t>(n_aff) || m.cols != static_cast<std::size_t>(n_eff))
    throw ConfigError({path, 0, 0}, "load_weights: the weights are " + std::to_string(m.rows) +
                                        " x " + std::to_string(m.cols) + ", the network is " +
                                        std::to_string(n_aff) + " x " + std::to_string(n_eff) +
                                        " (afferent x efferent)");
  const std::string sidecar = std::filesystem::path(path).replace_extension(".json").string();
  if (std::filesystem::exists(sidecar))
    check_sidecar(sidecar, read_file(sidecar, std::size_t(256) << 20), sidecar_json("", 0, 0));
  for (std::size_t j = 0; j < m.rows; ++j)
    std::copy_n(m.data.begin() + j * m.cols, m.cols, store.learning_row(static_cast<int>(j)));
}

}  // namespace hebbsim::networks
