// A library of the right API version built against other headers (another contract
// fingerprint): a changed virtual function or struct. The loader must refuse it.
#include <hebbsim/plugin.hpp>

extern "C" __attribute__((visibility("default"))) const hebbsim::LibraryInfo*
hebbsim_plugin_library() {
  static const hebbsim::LibraryInfo info{hebbsim::kApiVersion,
                                         hebbsim::kContract ^ 1,
                                         HEBBSIM_COMPILER " / " HEBBSIM_STDLIB,
                                         0,
                                         nullptr,
                                         0,
                                         nullptr};
  return &info;
}
