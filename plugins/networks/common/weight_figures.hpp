// The network's contributions to the report (hebbsim/figure.hpp), drawn from what it holds:
//  - Fig. 9-10: the weights from each channel of its first input to one joint's velocity
//    (figure_joint) at the shortest and the longest delay;
//  - Fig. 15: the weights from the two red pixel counters (channels named red*) with the
//    strongest weights to another joint's velocity (pixel_figure_joint), shortest delay;
//  - Fig. 11: the mean weight per delay over the time it learned.
// Heat maps share one colour scale per figure, symmetric around zero, saturating at the 99th
// percentile of the non-zero magnitudes (a few large weights would wash out the rest).
#pragma once

#include <hebbsim/figure.hpp>
#include <utility>
#include <vector>

#include "kernels.hpp"
#include "network_layout.hpp"
#include "network_params.hpp"
#include "population_code.hpp"

namespace hebbsim::networks {

// The weights as figures: `w` has `stride` floats per afferent neuron (WeightStore). Figures
// whose input or joint the network does not have are left out.
std::vector<Figure> weight_figures(const NetworkLayout& layout, const NetworkParams& params,
                                   const WeightBuffer& w, int stride);

// Mean weight per delay over the learning time: (learning time s, mean per delay) rows.
Figure mean_weight_figure(const NetworkParams& params,
                          const std::vector<std::pair<double, std::vector<double>>>& rows);

}  // namespace hebbsim::networks
