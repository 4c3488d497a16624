hebbsim_add_plugin(gaze SOURCES gaze.cpp ../common/head_turn.cpp)
target_include_directories(hebbsim_gaze PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
