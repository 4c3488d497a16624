#include "trace_format.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <hebbsim/config.hpp>

namespace hebbsim::devices {

namespace {

constexpr long long kMaxAttempt = 10000000;
constexpr double kMaxTime = 1e6, kMaxSpeed = 1000;

std::string fmt_number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// The fields of one line, each with its column.
struct Field {
  std::string text;
  int column;
};

std::vector<Field> fields_of(const std::string& line) {
  std::vector<Field> out{{"", 1}};
  for (size_t i = 0; i < line.size(); ++i) {
    if (line[i] == ',')
      out.push_back({"", static_cast<int>(i) + 2});
    else
      out.back().text += line[i];
  }
  return out;
}

long long whole(const Field& f, long long max, const Location& at, const char* what) {
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(f.text.c_str(), &end, 10);
  if (f.text.empty() || f.text.find_first_not_of("0123456789") != std::string::npos ||
      errno == ERANGE || v > static_cast<unsigned long long>(max))
    throw ConfigError(at, std::string(what) + " must be a whole number from 0 to " +
                              std::to_string(max) + ", not '" + f.text + "'");
  return static_cast<long long>(v);
}

double number(const Field& f, double lo, double hi, const Location& at, const char* what) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(f.text.c_str(), &end);
  // Decimal notation only: strtod would also take "nan", "inf", hex and leading spaces.
  if (f.text.empty() || f.text.find_first_not_of("0123456789.eE+-") != std::string::npos ||
      end != f.text.c_str() + f.text.size() || errno == ERANGE || !(v >= lo && v <= hi))
    throw ConfigError(at, std::string(what) + " must be a decimal number from " + fmt_number(lo) +
                              " to " + fmt_number(hi) + ", not '" + f.text + "'");
  return v;
}

}  // namespace

std::map<TraceKey, DeviceInput> parse_trace(const std::string& text, const std::string& path) {
  std::map<TraceKey, DeviceInput> inputs;
  size_t at = 0;
  int line_no = 0;
  TraceKey last{-1, -1};
  bool header = false;
  while (at < text.size()) {
    size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(at, end - at);
    at = end + 1;
    ++line_no;
    const Location where{path, line_no, 1};
    if (!header) {
      if (!line.empty() && line[0] == '#') continue;  // the session's header (hebbsim teach)
      if (line != kTraceHeader)
        throw ConfigError(where,
                          "not a device trace: its first line after any '#' lines must "
                          "be '" +
                              std::string(kTraceHeader) + "'");
      header = true;
      continue;
    }
    const std::vector<Field> f = fields_of(line);
    if (f.size() != 9)
      throw ConfigError(where, "a row has 9 fields (" + std::string(kTraceHeader) + "), this one " +
                                   std::to_string(f.size()));
    auto loc = [&](size_t i) { return Location{path, line_no, f[i].column}; };
    const int attempt = static_cast<int>(whole(f[0], kMaxAttempt, loc(0), "attempt"));
    const double t = number(f[1], 0, kMaxTime, loc(1), "t");
    DeviceInput d;
    for (int k = 0; k < 3; ++k) {
      d.linear[k] = number(f[2 + k], -kMaxSpeed, kMaxSpeed, loc(2 + k), "a velocity");
      d.angular[k] = number(f[5 + k], -kMaxSpeed, kMaxSpeed, loc(5 + k), "a velocity");
    }
    d.buttons = static_cast<std::uint32_t>(whole(f[8], 0xFFFFFFFFLL, loc(8), "buttons"));
    const TraceKey key{attempt, std::llround(t * 1e6)};
    if (key <= last)
      throw ConfigError(loc(0),
                        "rows must be in order of attempt and time, each once: this one "
                        "does not come after the row before");
    last = key;
    inputs[key] = d;
  }
  if (!header)
    throw ConfigError({path, line_no + 1, 1},
                      "a device trace needs its header line '" + std::string(kTraceHeader) + "'");
  return inputs;
}

std::string trace_row(int attempt, double t, const DeviceInput& input) {
  char row[256];
  std::snprintf(row, sizeof row, "%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%u\n", attempt, t,
                input.linear.x(), input.linear.y(), input.linear.z(), input.angular.x(),
                input.angular.y(), input.angular.z(), input.buttons);
  return row;
}

}  // namespace hebbsim::devices
