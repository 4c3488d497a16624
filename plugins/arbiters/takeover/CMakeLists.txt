hebbsim_add_plugin(takeover SOURCES takeover.cpp rules.cpp)
