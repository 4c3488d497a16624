#include "left_target_only.hpp"

HEBBSIM_PLUGIN(LeftTargetOnly, Task, "left_target_only",
               "object pushing that succeeds only at the left target (example)");
