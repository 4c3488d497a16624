// Object pushing (paper §IV): the SDK's PushingTask as it is (hebbsim/pushing_task.hpp).
#include <hebbsim/pushing_task.hpp>

HEBBSIM_PLUGIN(hebbsim::tasks::PushingTask, Task, "object_pushing",
               "push a red cube from a random start in a d x d square to one of the green targets");
