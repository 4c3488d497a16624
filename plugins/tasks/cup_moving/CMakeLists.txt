hebbsim_add_plugin(cup_moving SOURCES cup_moving.cpp)
