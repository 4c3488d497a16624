hebbsim_add_plugin(manual SOURCES manual.cpp)
