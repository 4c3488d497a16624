// Text of numbers and file names in the network's messages and output files.
#pragma once

#include <cctype>
#include <sstream>
#include <string>

namespace hebbsim::networks {

// A double with 17 significant digits: the text reads back as the same double.
inline std::string number(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

// Phase names become file names.
inline std::string file_safe(const std::string& name) {
  std::string out = name.empty() ? "phase" : name;
  for (char& c : out)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) c = '_';
  return out;
}

}  // namespace hebbsim::networks
