# The input device plugin: the keyboard and game controllers through SDL2, the
# SpaceNavigator through libspnav, recorded traces from a file.
#
# The SDL2 and libspnav backends are a library of their own (device_input.so, beside the
# plugin; not a plugin file, so the loader's scan skips it), opened when a device is: every
# hebbsim process scans the plugin libraries, and none should load SDL2 with its X11,
# Wayland and PulseAudio libraries (about 45) unless it reads a device.
find_package(SDL2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(spnav REQUIRED IMPORTED_TARGET spnav)

add_library(hebbsim_device_input MODULE keyboard.cpp gamepad.cpp spacenav.cpp input_library.cpp)
set_target_properties(hebbsim_device_input PROPERTIES PREFIX "" OUTPUT_NAME device_input
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(hebbsim_device_input PRIVATE -Wall -Wextra)
target_link_libraries(hebbsim_device_input PRIVATE hebbsim::sdk SDL2::SDL2 PkgConfig::spnav)
if(DEFINED HEBBSIM_PLUGIN_OUTPUT_DIR)  # beside the plugin, where it looks for it
  set_target_properties(hebbsim_device_input PROPERTIES LIBRARY_OUTPUT_DIRECTORY
                        ${HEBBSIM_PLUGIN_OUTPUT_DIR})
endif()
if(DEFINED HEBBSIM_INSTALL_PLUGIN_DIR)
  set_target_properties(hebbsim_device_input PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
  install(TARGETS hebbsim_device_input LIBRARY DESTINATION ${HEBBSIM_INSTALL_PLUGIN_DIR})
endif()

hebbsim_add_plugin(device SOURCES device.cpp trace.cpp trace_format.cpp open_input.cpp LIBRARIES ${CMAKE_DL_LIBS})
add_dependencies(hebbsim_device hebbsim_device_input)
