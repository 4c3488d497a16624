hebbsim_add_plugin(gaze SOURCES gaze.cpp)
