// The runtime's door to libhebbsim_teach (teach/live_window.hpp): loaded on first use.
#include "module.hpp"
#include "teach/live_window.hpp"

namespace hebbsim {

std::unique_ptr<LiveWindow> open_live_window(const LiveWindow::Options& options) {
  using Open = LiveWindow* (*)(const LiveWindow::Options&);
  static const auto open =
      reinterpret_cast<Open>(module_symbol("libhebbsim_teach.so", "hebbsim_open_live_window"));
  return std::unique_ptr<LiveWindow>(open(options));
}

}  // namespace hebbsim
