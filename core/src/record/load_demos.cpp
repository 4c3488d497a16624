// The runtime's side of datasets (record/demos.hpp): libhebbsim_demos is loaded on first use,
// and a dataset is read by it only in a child process with memory and time limits.
#include <fcntl.h>
#include <fmt/format.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <hebbsim/files.hpp>
#include <nlohmann/json.hpp>

#include "module.hpp"
#include "record/demo_stream.hpp"
#include "record/demos.hpp"

namespace hebbsim {

namespace {

using demo_stream::Value;

// What a dataset may be, and what reading one may cost.
constexpr std::uint64_t kMaxDatasetBytes = std::uint64_t(1) << 30;
constexpr long long kMaxSamples = 10000000, kMaxAttempts = 10000000;
constexpr const char* kFormat = "hebbsim.demos/2";  // the layout of record/demos.hpp

// The address space this process has mapped now (a child's limit is this plus its budget:
// a sanitizer's reservations are counted in it too).
std::uint64_t mapped_bytes() {
  char buf[64] = {};
  const int fd = ::open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return 0;
  const ssize_t n = ::read(fd, buf, sizeof buf - 1);
  ::close(fd);
  return n > 0 ? std::strtoull(buf, nullptr, 10) * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE))
               : 0;
}

// Runs `read` in a child process (at most `memory` more bytes of address space, `seconds` of
// CPU and of wall-clock time, no file written, no core dump): what it produced, and how the
// child ended ("" when it exited 0, else why).
std::string in_limited_child(const std::function<int(std::string&)>& read, std::uint64_t memory,
                             int seconds, std::uint64_t max_output, std::string& ended) {
  int pipe_fds[2];
  if (::pipe2(pipe_fds, O_CLOEXEC) != 0) throw std::runtime_error("cannot make a pipe");
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("cannot fork: ") + std::strerror(errno));
  if (pid == 0) {
    ::close(pipe_fds[0]);
    // Its death is the answer: no handler of the parent's (a sanitizer's, a fuzzer's) in it.
    for (int s :
         {SIGINT, SIGTERM, SIGHUP, SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL, SIGXCPU, SIGXFSZ})
      std::signal(s, SIG_DFL);
    const rlimit none{0, 0}, cpu{rlim_t(seconds), rlim_t(seconds) + 1};
    const rlim_t as = mapped_bytes() + memory;
    const rlimit space{as, as};
    setrlimit(RLIMIT_CORE, &none);
    setrlimit(RLIMIT_FSIZE, &none);
    setrlimit(RLIMIT_CPU, &cpu);
    setrlimit(RLIMIT_AS, &space);
    std::string out;
    int code = 2;
    try {
      code = read(out);
    } catch (...) {
      code = 3;  // out of memory under the limit, most likely
    }
    for (std::size_t at = 0; at < out.size();) {
      const ssize_t w = ::write(pipe_fds[1], out.data() + at, out.size() - at);
      if (w <= 0) _exit(4);
      at += static_cast<std::size_t>(w);
    }
    _exit(code);  // no atexit handlers, no leak check: the child only reads
  }
  ::close(pipe_fds[1]);
  std::string out;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
  bool too_long = false, too_much = false;
  char buf[1 << 16];
  while (true) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
        deadline - std::chrono::steady_clock::now());
    pollfd p{pipe_fds[0], POLLIN, 0};
    const int ready = left.count() > 0 ? ::poll(&p, 1, static_cast<int>(left.count())) : 0;
    if (ready < 0 && errno == EINTR) continue;
    if (ready == 0) {
      too_long = true;
      break;
    }
    const ssize_t n = ::read(pipe_fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    out.append(buf, static_cast<std::size_t>(n));
    if (out.size() > max_output) {
      too_much = true;
      break;
    }
  }
  ::close(pipe_fds[0]);
  if (too_long || too_much) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (too_long)
    ended = fmt::format("reading it took longer than {} s (stopped)", seconds);
  else if (too_much)
    ended = "reading it gave more than its size can justify (stopped)";
  else if (WIFSIGNALED(status) && WTERMSIG(status) == SIGXCPU)
    ended = fmt::format("reading it took more than {} s of CPU (stopped)", seconds);
  else if (WIFSIGNALED(status))
    ended = fmt::format("libhdf5 crashed reading it (signal {}: {})", WTERMSIG(status),
                        strsignal(WTERMSIG(status)));
  else if (WEXITSTATUS(status) == 3)
    ended = "reading it needed more memory than its size can justify";
  else if (WEXITSTATUS(status) != 0 && WEXITSTATUS(status) != 2)  // 2: refused, and said why
    ended = fmt::format("it could not be read (exit {})", WEXITSTATUS(status));
  return out;
}

// The values the child read, checked one by one; every error names the file and the place.
class Checked {
 public:
  Checked(std::string path, std::map<std::string, Value> values)
      : path_(std::move(path)), values_(std::move(values)) {}

  [[noreturn]] void fail(const std::string& name, const std::string& why) const {
    throw ConfigError({path_, 0, 0}, name + ": " + why);
  }
  const Value* find(const std::string& name) const {
    const auto it = values_.find(name);
    return it == values_.end() ? nullptr : &it->second;
  }
  const Value& get(const std::string& name) const {
    const Value* v = find(name);
    if (!v) fail(name, "is missing");
    if (v->kind == Value::Refused) fail(name, v->text);
    return *v;
  }
  long long whole(const std::string& name, long long lo, long long hi) const {
    const Value& v = get(name);
    long long n = v.i;
    if (v.kind == Value::Real) {
      if (!(std::isfinite(v.f) && v.f == std::floor(v.f) && v.f >= -9e18 && v.f <= 9e18))
        fail(name, fmt::format("is {}, not a whole number", v.f));
      n = static_cast<long long>(v.f);
    } else if (v.kind != Value::Int) {
      fail(name, "is not a number");
    }
    if (n < lo || n > hi) fail(name, fmt::format("is {}, not in [{}, {}]", n, lo, hi));
    return n;
  }
  double real(const std::string& name, double lo, double hi) const {
    const Value& v = get(name);
    if (v.kind != Value::Real && v.kind != Value::Int) fail(name, "is not a number");
    const double x = v.kind == Value::Real ? v.f : static_cast<double>(v.i);
    if (!(x >= lo && x <= hi))
      fail(name, fmt::format("is {}, not a finite number in [{}, {}]", x, lo, hi));
    return x;
  }
  const std::string& text(const std::string& name) const {
    const Value& v = get(name);
    if (v.kind != Value::Text) fail(name, "is not a text");
    return v.text;
  }
  const Value& array(const std::string& name) const {
    const Value& v = get(name);
    if (v.kind != Value::Array) fail(name, "is not a dataset of numbers");
    return v;
  }
  // Every name that starts with `prefix` and has no '/' or '@' after it.
  std::vector<std::string> members(const std::string& prefix) const {
    std::vector<std::string> out;
    for (auto it = values_.lower_bound(prefix); it != values_.end(); ++it) {
      if (it->first.compare(0, prefix.size(), prefix) != 0) break;
      const std::string rest = it->first.substr(prefix.size());
      if (!rest.empty() && rest.find_first_of("/@") == std::string::npos) out.push_back(rest);
    }
    return out;
  }

 private:
  std::string path_;
  std::map<std::string, Value> values_;
};

// demo_N names with N a number written as hebbsim writes it (no sign, no leading zeros).
long long demo_number(const std::string& name) {
  const std::string digits = name.substr(5);
  if (digits.empty() || digits.size() > 9 || (digits.size() > 1 && digits[0] == '0') ||
      digits.find_first_not_of("0123456789") != std::string::npos)
    return -1;
  return std::stoll(digits);
}

// The demonstrations data/demo_0 ... demo_N-1, as many as data@num_demos says (`num_demos`): N.
size_t checked_demo_count(const Checked& c, long long num_demos) {
  std::vector<long long> numbers;
  for (const std::string& m : c.members("data/"))
    if (m.rfind("demo_", 0) == 0) {
      if (demo_number(m) < 0) c.fail("data/" + m, "is not named demo_N");
      numbers.push_back(demo_number(m));
    }
  std::sort(numbers.begin(), numbers.end());
  for (size_t k = 0; k < numbers.size(); ++k)
    if (numbers[k] != static_cast<long long>(k))
      c.fail(fmt::format("data/demo_{}", k), "is missing (the demonstrations are numbered from 0)");
  if (static_cast<long long>(numbers.size()) != num_demos)
    c.fail("data@num_demos",
           fmt::format("says {} demonstrations, the file holds {}", num_demos, numbers.size()));
  return numbers.size();
}

// The signals of demonstration `at` (its obs/ datasets), one sample per time of `d`.
void checked_signals(const Checked& c, const std::string& at, ParseBudget& budget, ReplayDemo& d) {
  for (const std::string& signal : c.members(at + "/obs/")) {
    const std::string name = at + "/obs/" + signal;
    const Value& v = c.array(name);
    const std::uint64_t cols = v.dims.size() == 2 ? v.dims[1] : 1;
    if (v.dims[0] != d.times.size())
      c.fail(name, fmt::format("has {} samples for {} times", v.dims[0], d.times.size()));
    budget.take(d.times.size() * (sizeof(std::vector<double>) + 16 + cols * sizeof(double)), name);
    std::vector<std::vector<double>> samples(d.times.size());
    for (size_t r = 0; r < samples.size(); ++r) {
      samples[r].assign(v.data.begin() + static_cast<long>(r * cols),
                        v.data.begin() + static_cast<long>((r + 1) * cols));
      for (double x : samples[r])  // NaN is a signal's "no value", as on the bus
        if (std::isinf(x)) c.fail(name, fmt::format("sample {} holds {}", r, x));
    }
    d.signals.emplace_back(signal, std::move(samples));
  }
}

// Demonstration `at` (data/demo_K): its attributes, times and signals; its phase in `phase`.
ReplayDemo checked_demo(const Checked& c, const std::string& at, ParseBudget& budget,
                        std::string& phase) {
  ReplayDemo d;
  d.number = static_cast<int>(c.whole(at + "@number", 0, kMaxAttempts));
  phase = c.text(at + "@phase");
  if (!is_safe_name(phase)) c.fail(at + "@phase", "'" + phase + "' is not a phase name");
  d.success = c.whole(at + "@success", 0, 1) == 1;
  d.reason = c.text(at + "@reason");
  if (d.reason.size() > 4096) c.fail(at + "@reason", "is longer than 4096 bytes");
  d.robot_from_s = c.real(at + "@robot_from_s", -1, 1e6);
  d.stopped_at_s = c.real(at + "@stopped_at_s", -1, 1e6);
  const Value& time = c.array(at + "/time");
  if (time.dims.size() != 1) c.fail(at + "/time", "is not one-dimensional");
  if (time.dims[0] > static_cast<std::uint64_t>(kMaxSamples))
    c.fail(at + "/time", fmt::format("has {} samples, more than {}", time.dims[0], kMaxSamples));
  d.times = time.data;
  for (size_t i = 0; i < d.times.size(); ++i)
    if (!(d.times[i] >= 0 && d.times[i] <= 1e6) || (i > 0 && !(d.times[i] > d.times[i - 1])))
      c.fail(at + "/time", fmt::format("sample {} is {}: times are finite, from 0 to 10^6 s, "
                                       "and increase",
                                       i, d.times[i]));
  if (c.find(at + "@num_samples") &&
      c.whole(at + "@num_samples", 0, kMaxSamples) != static_cast<long long>(d.times.size()))
    c.fail(at + "@num_samples",
           fmt::format("says {}, the time dataset has {} samples",
                       c.whole(at + "@num_samples", 0, kMaxSamples), d.times.size()));
  checked_signals(c, at, budget, d);
  return d;
}

DemoFile checked_dataset(const std::string& path, const Checked& c, ParseBudget budget) {
  DemoFile f;
  f.path = path;
  if (c.text("data@format") != kFormat)
    c.fail("data@format", "is '" + c.text("data@format") + "', not " + kFormat);
  const long long num_demos = c.whole("data@num_demos", 0, kMaxAttempts);
  const long long total = c.whole("data@total", 0, kMaxAttempts * kMaxSamples);
  const size_t demos = checked_demo_count(c, num_demos);
  long long samples = 0;
  for (size_t k = 0; k < demos; ++k) {
    std::string phase;
    ReplayDemo d = checked_demo(c, fmt::format("data/demo_{}", k), budget, phase);
    samples += static_cast<long long>(d.times.size());
    f.by_phase[phase].push_back(std::move(d));
  }
  if (samples != total)
    c.fail("data@total",
           fmt::format("says {} samples, the demonstrations hold {}", total, samples));
  if (const Value* hash = c.find("data@hebbsim_fingerprint"); hash && hash->kind == Value::Text) {
    Fingerprint fp;
    fp.hash = hash->text;
    try {
      const nlohmann::json parts = nlohmann::json::parse(c.text("data@hebbsim_fingerprint_parts"));
      for (const auto& [part, h] : parts.items()) fp.parts[part] = h.get<std::string>();
    } catch (const nlohmann::json::exception& e) {
      c.fail("data@hebbsim_fingerprint_parts",
             std::string("is not a JSON object of texts: ") + e.what());
    }
    f.fingerprint = fp;
  }
  return f;
}

bool looks_like_hdf5(const std::string& image) {
  // The signature is at 0, 512, 1024, 2048, ... (after a user block).
  static const std::string kSignature("\x89HDF\r\n\x1a\n", 8);
  for (std::size_t at = 0; at + 8 <= image.size(); at = at ? 2 * at : 512)
    if (image.compare(at, 8, kSignature) == 0) return true;
  return false;
}

}  // namespace

const std::vector<ReplayDemo>* DemoFile::demos(const std::string& phase) const {
  auto it = by_phase.find(phase);
  return it == by_phase.end() ? nullptr : &it->second;
}

std::unique_ptr<DemoRecorder> record_demos(const std::string& path, const ExperimentSpec& spec,
                                           const Fingerprint& fingerprint, bool learning_only) {
  using Make =
      DemoRecorder* (*)(const std::string&, const ExperimentSpec&, const Fingerprint&, bool);
  static const auto make =
      reinterpret_cast<Make>(module_symbol("libhebbsim_demos.so", "hebbsim_record_demos"));
  return std::unique_ptr<DemoRecorder>(make(path, spec, fingerprint, learning_only));
}

DemoFile open_demos(const std::string& path) {
  InputFile file(path, kMaxDatasetBytes);
  const std::string image = file.read_all();
  if (!looks_like_hdf5(image))
    throw ConfigError({path, 0, 0},
                      "is not an HDF5 file (a dataset of `hebbsim run --record` or `teach`)");
  // What the values may take: the file's size in doubles, and room for compression.
  const std::uint64_t budget = 16 * image.size() + (std::uint64_t(64) << 20);
  using Extract = int (*)(const std::string&, std::uint64_t, std::string&);
  static const auto extract =
      reinterpret_cast<Extract>(module_symbol("libhebbsim_demos.so", "hebbsim_extract_demos"));
  // A dataset of `--record` reads in well under a second per 8 MiB; a crafted one can make
  // libhdf5 loop (fuzz_demos found one of 27 KB): 3 s and 1 s per 8 MiB, CPU and wall.
  const int seconds = 3 + static_cast<int>(image.size() >> 23);
  std::string ended;
  const std::string stream =
      in_limited_child([&](std::string& out) { return extract(image, budget, out); },
                       2 * budget + 2 * image.size() + (std::uint64_t(512) << 20), seconds,
                       budget + (1 << 20), ended);
  if (!ended.empty()) throw ConfigError({path, 0, 0}, ended);
  return demos_from_stream(path, stream, budget);
}

DemoFile demos_from_stream(const std::string& path, const std::string& stream,
                           std::uint64_t budget) {
  ParseBudget decoding(path, budget + (1 << 20));
  std::string error;
  std::map<std::string, Value> values;
  try {
    values = demo_stream::decode(stream, decoding, error);
  } catch (const std::runtime_error& e) {
    if (error.empty()) error = std::string("its reader sent a broken record: ") + e.what();
  }
  if (!error.empty()) throw ConfigError({path, 0, 0}, error);
  return checked_dataset(path, Checked(path, std::move(values)),
                         ParseBudget(path, 8 * stream.size() + (std::uint64_t(64) << 20)));
}

}  // namespace hebbsim
