// device_trace.csv, the format of a recorded input (what `device: trace` plays back), read
// strictly: after any lines that begin with '#' (what `hebbsim teach` writes there about the
// session, docs/teaching.md), the header `attempt,t,vx,vy,vz,wx,wy,wz,buttons`, then one row
// per device step, nine fields, no spaces, rows in order of attempt and time, each (attempt,
// t) once:
//   attempt  a whole number from 0 to 10^7 (the attempt over the run, from 0)
//   t        seconds into the attempt, a decimal number from 0 to 10^6
//   vx..wz   the palm's linear (m/s) and angular (rad/s) velocity, decimal numbers of at
//            most 1000 in size (no nan, no inf)
//   buttons  a whole number from 0 to 2^32 - 1, bit i = button i held
// Every error is a ConfigError at FILE:LINE:COL.
#pragma once

#include <hebbsim/device.hpp>
#include <map>
#include <string>
#include <utility>

namespace hebbsim::devices {

inline constexpr const char* kTraceHeader = "attempt,t,vx,vy,vz,wx,wy,wz,buttons";

using TraceKey = std::pair<int, long long>;  // attempt, time in microseconds
std::map<TraceKey, DeviceInput> parse_trace(const std::string& text, const std::string& path);

// One row as the device plugin writes it.
std::string trace_row(int attempt, double t, const DeviceInput& input);

}  // namespace hebbsim::devices
