# A plugin built out of tree against an installed hebbsim:
#   cmake -S examples/third_party_plugin -B build-example -DCMAKE_PREFIX_PATH=<hebbsim prefix>
#   cmake --build build-example
#   hebbsim run examples/third_party_plugin/experiment.yaml --plugin-path build-example
cmake_minimum_required(VERSION 3.20)
project(hebbsim_sine_sensor LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(hebbsim REQUIRED)
hebbsim_add_plugin(sine_sensor SOURCES sine_sensor.cpp)
set_target_properties(hebbsim_sine_sensor PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
