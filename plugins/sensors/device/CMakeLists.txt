# The input device plugin: the keyboard and game controllers through SDL2, the
# SpaceNavigator through libspnav, recorded traces from a file.
find_package(SDL2 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(spnav REQUIRED IMPORTED_TARGET spnav)
hebbsim_add_plugin(device SOURCES device.cpp keyboard.cpp gamepad.cpp spacenav.cpp trace.cpp
                   LIBRARIES SDL2::SDL2 PkgConfig::spnav)
