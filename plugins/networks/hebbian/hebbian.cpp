// Baseline: the plain Hebbian rule of the authors' earlier work (dw = eta*u*e, no
// prediction term), otherwise the same network as predictive_hebbian.
#include "associative_network.hpp"

namespace hebbsim::networks {

class Hebbian : public AssociativeNetwork {
 public:
  Hebbian() : AssociativeNetwork("hebbian") {}
  static std::vector<ParamSpec> parameters() { return AssociativeNetwork::parameters("hebbian"); }
};

}  // namespace hebbsim::networks

HEBBSIM_PLUGIN(hebbsim::networks::Hebbian, Network, "hebbian",
               "plain Hebbian baseline (dw = eta*u*e) on the same time-delayed Gaussian "
               "input as predictive_hebbian");
