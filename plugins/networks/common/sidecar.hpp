// The sidecar of a weights file, checked against this network's: everything that describes
// the layout (format, dtype, shape, delays, rate, codes, rows, columns) must be the same;
// what was learnt, and by which rule, may differ.
#pragma once

#include <string>

namespace hebbsim::networks {

// `text` is the sidecar at `path`; `ours` the sidecar this network would write. Throws
// ConfigError (at FILE:LINE:COL) when it is not JSON, std::runtime_error naming the first
// thing that differs.
void check_sidecar(const std::string& path, const std::string& text, const std::string& ours);

}  // namespace hebbsim::networks
