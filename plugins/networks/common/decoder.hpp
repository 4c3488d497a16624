// Reading the prediction network out: per joint, the command from its population's
// efferent activations (wta, centroid or gaussian), and the stop flag from the activations'
// strength.
#pragma once

#include <vector>

#include "network_layout.hpp"
#include "network_params.hpp"
#include "population_code.hpp"

namespace hebbsim::networks {

class Decoder {
 public:
  Decoder() = default;
  // `layout` must outlive this.
  Decoder(const NetworkParams& params, const NetworkLayout& layout)
      : kind_(params.decoder),
        window_(params.decoder_window),
        stop_threshold_(params.stop_threshold),
        joints_(&layout.joints) {}

  // command[j] for every joint from activation[0 .. n_eff); returns the stop flag: 1 when
  // the mean over joints of the per-joint maximum activation is below the threshold, else 0.
  double decode(const Weight* activation, std::vector<double>& command) const;

 private:
  DecoderKind kind_ = DecoderKind::WinnerTakeAll;
  int window_ = 2;
  double stop_threshold_ = 0.1;
  const std::vector<Population>* joints_ = nullptr;
};

}  // namespace hebbsim::networks
