hebbsim_add_plugin(pixel_counters SOURCES pixel_counters.cpp)
# The counting and drawing code is core's (render/pixel_counts.hpp), shared with the video.
target_include_directories(hebbsim_pixel_counters PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
