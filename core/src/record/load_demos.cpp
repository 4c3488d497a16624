// The runtime's door to libhebbsim_demos (record/demos.hpp): loaded on first use.
#include "module.hpp"
#include "record/demos.hpp"

namespace hebbsim {

std::unique_ptr<DemoRecorder> record_demos(const std::string& path, const ExperimentSpec& spec,
                                           bool learning_only) {
  using Make = DemoRecorder* (*)(const std::string&, const ExperimentSpec&, bool);
  static const auto make =
      reinterpret_cast<Make>(module_symbol("libhebbsim_demos.so", "hebbsim_record_demos"));
  return std::unique_ptr<DemoRecorder>(make(path, spec, learning_only));
}

std::unique_ptr<DemoFile> open_demos(const std::string& path) {
  using Open = DemoFile* (*)(const std::string&);
  static const auto open =
      reinterpret_cast<Open>(module_symbol("libhebbsim_demos.so", "hebbsim_open_demos"));
  return std::unique_ptr<DemoFile>(open(path));
}

}  // namespace hebbsim
