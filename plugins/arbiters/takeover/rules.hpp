// The arbiter's rules: each looks at the attempt and the bus and may change who acts. They
// run in the order the experiment lists them, every control tick.
#pragma once

#include <hebbsim/plugin.hpp>
#include <memory>
#include <string>
#include <vector>

namespace hebbsim::arbiters {

// Who acts now.
struct Control {
  bool robot = false;        // the robot acts (else the teacher)
  bool stopped = false;      // the acting robot was told to stop: the arm holds still
  double stopped_at_s = -1;  // since when
};

// The signals the arbiter chooses between.
struct Sources {
  std::string teacher, robot, stop;
};

class Rule {
 public:
  virtual ~Rule() = default;
  virtual void begin(Context& /*ctx*/) {}
  virtual void apply(Context& ctx, Control& control) = 0;
  virtual void end(Context& /*ctx*/, const Control& /*control*/) {}  // attempts.csv columns
};

// The rules a `rules` parameter lists (names, or maps {rule: name, ...}); they declare the
// signals they read. Errors point at the entry.
std::vector<std::unique_ptr<Rule>> make_rules(const Node& list, const Sources& sources,
                                              Context& ctx);

}  // namespace hebbsim::arbiters
