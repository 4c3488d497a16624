# The bundled plugins. Built in tree with hebbsim, or on their own against an installed
# hebbsim, exactly as a third party builds theirs:
#   cmake -S plugins -B build-plugins -DCMAKE_PREFIX_PATH=<hebbsim prefix>
cmake_minimum_required(VERSION 3.20)
if(NOT TARGET hebbsim::sdk)
  project(hebbsim_plugins LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  find_package(hebbsim REQUIRED)
  set(HEBBSIM_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/plugins)
endif()

add_subdirectory(actuators/gaze)
add_subdirectory(actuators/joint_velocity)
add_subdirectory(arbiters/takeover)
add_subdirectory(networks)
add_subdirectory(sensors/joint_encoders)
add_subdirectory(sensors/pixel_counters)
add_subdirectory(tasks/object_pushing)
add_subdirectory(tasks/random_sphere)
add_subdirectory(tasks/two_button)
add_subdirectory(teachers/scripted)
