hebbsim_add_plugin(two_button SOURCES two_button.cpp)
