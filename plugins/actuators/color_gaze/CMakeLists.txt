# Out of tree the plugins project has not looked for OpenCV: ask here (a no-op in tree).
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
hebbsim_add_plugin(color_gaze SOURCES color_gaze.cpp ../common/head_turn.cpp
                   LIBRARIES ${OpenCV_LIBS})
target_include_directories(hebbsim_color_gaze PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common
                           ${OpenCV_INCLUDE_DIRS})
