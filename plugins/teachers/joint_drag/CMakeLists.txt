hebbsim_add_plugin(joint_drag SOURCES joint_drag.cpp)
