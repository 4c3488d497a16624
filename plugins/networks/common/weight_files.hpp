// The weights files: weights_<phase>.npy (float32, afferent x efferent, the committed
// weights) and its JSON sidecar, which names every row and column; loading checks the
// shape and, when the sidecar is there, that it describes this network's layout.
#pragma once

#include <hebbsim/npy.hpp>
#include <string>
#include <utility>

#include "network_layout.hpp"
#include "network_params.hpp"
#include "weight_store.hpp"

namespace hebbsim::networks {

class WeightFiles {
 public:
  WeightFiles() = default;
  // `params` and `layout` must outlive this; `rule` is the rule's name.
  WeightFiles(const NetworkParams& params, const NetworkLayout& layout, std::string rule)
      : params_(&params), layout_(&layout), rule_(std::move(rule)) {}

  // The sidecar's text.
  std::string sidecar_json(const std::string& phase, long attempts_committed,
                           double learn_time_s) const;
  // The committed weights to `path` (.npy) and the sidecar beside it (.json).
  void save(const std::string& path, const WeightStore& store, const std::string& phase,
            long attempts_committed, double learn_time_s) const;
  // `weights`, read from `path`, into the learning weights; throws ConfigError (at the file)
  // on a layout mismatch.
  void load(const NpyMatrix& weights, const std::string& path, WeightStore& store) const;

 private:
  const NetworkParams* params_ = nullptr;
  const NetworkLayout* layout_ = nullptr;
  std::string rule_;
};

}  // namespace hebbsim::networks
