# Plugins built out of tree against an installed hebbsim:
#   cmake -S examples/third_party_plugin -B build-example -DCMAKE_PREFIX_PATH=<hebbsim prefix>
#   cmake --build build-example && ctest --test-dir build-example
#   hebbsim run examples/third_party_plugin/experiment.yaml --plugin-path build-example
cmake_minimum_required(VERSION 3.20)
project(hebbsim_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(hebbsim 9 REQUIRED)  # the plugin API it is written for (HEBBSIM_API_VERSION)

# One library, two plugins: sine_sensor and left_target_only.
hebbsim_add_plugin(example SOURCES sine_sensor.cpp left_target_only.cpp)
set_target_properties(hebbsim_example PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The task's unit test, on hebbsim/testing.hpp: no simulator needed.
find_package(GTest)
if(GTest_FOUND)
  enable_testing()
  add_executable(test_left_target_only test_left_target_only.cpp)
  target_link_libraries(test_left_target_only PRIVATE hebbsim::sdk GTest::gtest_main)
  add_test(NAME left_target_only COMMAND test_left_target_only)
endif()
