hebbsim_add_plugin(carry SOURCES carry.cpp)
