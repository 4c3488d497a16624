// A library that crashes as it is loaded (hostile_inputs.csv, plugin_crashes_on_load,
// plugin_crash_among_good): its constructor dies of SIGSEGV, as a damaged library can in the
// dynamic loader. The loader's trial load in a child process takes the crash; the host lists
// the library as refused. Before dying it writes what looks like the trial's progress
// markers (library.cpp) to stderr, as any library's output may: they must not mislead it.
#include <unistd.h>

#include <csignal>

namespace {

__attribute__((constructor)) void crash_on_load() {
  const char fake[] = "\x01not a number\n\x01" "99999999999999999999999\n\x01" "0\n";
  [[maybe_unused]] const ssize_t n = ::write(2, fake, sizeof fake - 1);
  std::signal(SIGSEGV, SIG_DFL);  // past any sanitizer's handler: a crash by the signal
  std::raise(SIGSEGV);
}

}  // namespace
