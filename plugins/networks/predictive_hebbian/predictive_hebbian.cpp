// The paper's predictive Hebbian network (Eq. 1-4): see README.md.
#include "associative_network.hpp"

namespace hebbsim::networks {

class PredictiveHebbian : public AssociativeNetwork {
 public:
  PredictiveHebbian() : AssociativeNetwork("predictive_hebbian") {}
  static std::vector<ParamSpec> parameters() {
    return AssociativeNetwork::parameters("predictive_hebbian");
  }
};

}  // namespace hebbsim::networks

HEBBSIM_PLUGIN(hebbsim::networks::PredictiveHebbian, Network, "predictive_hebbian",
               "two networks in parallel: learning (predictive Hebbian rule, Eq. 3) and "
               "prediction (Eq. 2) on Gaussian-coded, time-delayed sensor input");
