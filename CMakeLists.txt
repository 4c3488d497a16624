cmake_minimum_required(VERSION 3.20)
# The package's major version is the plugin API (HEBBSIM_API_VERSION, hebbsim/edge.hpp):
# find_package(hebbsim 9) finds an SDK whose plugins load into hebbsim 9.x.
file(STRINGS core/include/hebbsim/edge.hpp api_line REGEX "^#define HEBBSIM_API_VERSION [0-9]+$")
string(REGEX REPLACE ".* " "" HEBBSIM_API_VERSION "${api_line}")
project(hebbsim VERSION ${HEBBSIM_API_VERSION}.0.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Hidden by default: libhebbsim exports its SDK (HEBBSIM_API), a plugin its entry point.
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)

# ASan + UBSan over everything built here, plugins included (`make test` runs the whole
# ctest once more in such a tree, with clang): memory errors and undefined behaviour fail
# the tests. Without UBSan's vptr check: it reports false downcasts of classes whose type
# info is hidden in each library (plugins are built with hidden visibility), and it is the
# costliest check to compile.
option(HEBBSIM_SANITIZE "build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(HEBBSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr
                      -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()
# libFuzzer harnesses (fuzz/, clang only): scripts/fuzz.sh builds and runs them.
option(HEBBSIM_FUZZ "build the libFuzzer harnesses (needs clang)" OFF)

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set(HEBBSIM_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/plugins)
set(HEBBSIM_INSTALL_PLUGIN_DIR ${CMAKE_INSTALL_LIBDIR}/hebbsim/plugins)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)  # Boost.DLL (the plugin loader)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Simbody REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMesa REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(PLplot REQUIRED IMPORTED_TARGET plplot-c++)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)  # demonstration datasets
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)  # the hashes in status.json
find_package(SDL2 REQUIRED)                            # hebbsim teach: the live window
find_package(Threads REQUIRED)

include(cmake/hebbsimPlugin.cmake)

add_subdirectory(core)
if(HEBBSIM_SANITIZE)
  # An instrumented libhebbsim needs the sanitizer runtime in whatever links it, out of tree
  # too (the installed package says so; build with the same compiler).
  target_link_options(hebbsim_sdk INTERFACE -fsanitize=address,undefined)
endif()
add_subdirectory(plugins)

# The Python module (python/, `import hebbsim`): on when python3 and pybind11 are found; not
# in a sanitized tree (an instrumented library cannot be loaded into python3). Debian's
# python3 first, whose numpy, h5py and torch scripts/setup.sh installs (a python3 of pyenv's
# earlier on PATH has none of them).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
set(python_default OFF)
if(pybind11_FOUND AND NOT HEBBSIM_SANITIZE)
  set(python_default ON)
endif()
option(HEBBSIM_PYTHON "build the Python module (pybind11)" ${python_default})
if(HEBBSIM_PYTHON)
  add_subdirectory(python)
endif()

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
find_package(benchmark QUIET)
if(benchmark_FOUND AND NOT HEBBSIM_SANITIZE)
  add_subdirectory(bench)
endif()
if(HEBBSIM_FUZZ)
  add_subdirectory(fuzz)
endif()

# ---- install: the SDK (headers, libhebbsim, hebbsim::plugin, CMake package), the
# runtime and the executable, the plugins ----
install(DIRECTORY core/include/hebbsim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS hebbsim_sdk hebbsim_plugin EXPORT hebbsimTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS hebbsim_runtime hebbsim_gl hebbsim_codecs hebbsim_plot hebbsim_demos hebbsim_teach hebbsim_cli
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT hebbsimTargets NAMESPACE hebbsim:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hebbsim)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/hebbsimConfig.cmake.in
  ${PROJECT_BINARY_DIR}/hebbsimConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hebbsim)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hebbsimConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/hebbsimConfig.cmake ${PROJECT_BINARY_DIR}/hebbsimConfigVersion.cmake
              cmake/hebbsimPlugin.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hebbsim)
install(DIRECTORY scenes configs DESTINATION ${CMAKE_INSTALL_DATADIR}/hebbsim)
