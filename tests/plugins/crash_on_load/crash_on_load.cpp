// A library that crashes as it is loaded (hostile_inputs.csv, plugin_crashes_on_load): its
// constructor dies of SIGSEGV, as a damaged library can in the dynamic loader. The loader's
// trial load in a child process takes the crash; the host lists the library as refused.
#include <csignal>

namespace {

__attribute__((constructor)) void crash_on_load() {
  std::signal(SIGSEGV, SIG_DFL);  // past any sanitizer's handler: a crash by the signal
  std::raise(SIGSEGV);
}

}  // namespace
