// Decodes the efferent activations: see decoder.hpp.
#include "decoder.hpp"

#include <algorithm>
#include <cmath>

namespace hebbsim::networks {

double Decoder::decode(const Weight* activation, std::vector<double>& command) const {
  const std::vector<Population>& joints = *joints_;
  double max_sum = 0;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const Population& p = joints[j];
    const Weight* a = activation + p.offset;
    const int n = p.code.neurons();
    const int peak = static_cast<int>(std::max_element(a, a + n) - a);
    max_sum += a[peak];
    double value = p.code.centre(peak);
    if (kind_ == DecoderKind::Centroid) {
      double mass = 0, moment = 0;
      for (int k = std::max(0, peak - window_); k <= std::min(n - 1, peak + window_); ++k) {
        if (a[k] <= 0) continue;
        mass += a[k];
        moment += a[k] * p.code.centre(k);
      }
      if (mass > 0) value = moment / mass;
    } else if (kind_ == DecoderKind::Gaussian && peak > 0 && peak < n - 1 && a[peak - 1] > 0 &&
               a[peak + 1] > 0) {
      // log of a Gaussian is a parabola: its vertex through three neighbouring neurons.
      const double l0 = std::log(static_cast<double>(a[peak - 1]));
      const double l1 = std::log(static_cast<double>(a[peak]));
      const double l2 = std::log(static_cast<double>(a[peak + 1]));
      const double curvature = l0 - 2 * l1 + l2;
      if (curvature < 0)
        value += std::clamp(0.5 * (l0 - l2) / curvature, -0.5, 0.5) * p.code.spacing();
    }
    command[j] = value;
  }
  return max_sum / static_cast<double>(joints.size()) < stop_threshold_ ? 1.0 : 0.0;
}

}  // namespace hebbsim::networks
