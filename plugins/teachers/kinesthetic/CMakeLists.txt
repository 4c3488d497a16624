hebbsim_add_plugin(kinesthetic SOURCES kinesthetic.cpp)
