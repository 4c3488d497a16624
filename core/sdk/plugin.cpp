// The interfaces' destructors live here, so their vtables and type information exist once,
// in libhebbsim, whichever library uses them.
#include <hebbsim/plugin.hpp>

namespace hebbsim {

World::~World() = default;
Context::~Context() = default;
Plugin::~Plugin() = default;

const char* to_string(Kind kind) {
  switch (kind) {
    case Kind::Actuator:
      return "actuator";
    case Kind::Sensor:
      return "sensor";
    case Kind::Task:
      return "task";
    case Kind::Teacher:
      return "teacher";
    case Kind::Network:
      return "network";
    case Kind::Arbiter:
      return "arbiter";
  }
  return "?";
}

const char* phase_of(Kind kind) {
  switch (kind) {
    case Kind::Actuator:
      return "actuate";
    case Kind::Sensor:
      return "sense";
    case Kind::Task:
      return "task";
    case Kind::Teacher:
      return "teach";
    case Kind::Network:
      return "learn/predict";
    case Kind::Arbiter:
      return "arbitrate";
  }
  return "?";
}

}  // namespace hebbsim
