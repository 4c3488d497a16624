# libhebbsim (target hebbsim::sdk): what plugins link against — configuration, parameters,
# the bus, the task and vision pieces, the test kit. Hidden visibility: only what
# core/include/hebbsim/ marks HEBBSIM_API is exported.
file(GLOB sdk_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sdk/*.cpp)
list(REMOVE_ITEM sdk_sources ${CMAKE_CURRENT_SOURCE_DIR}/sdk/plugin_entry.cpp)
add_library(hebbsim_sdk SHARED ${sdk_sources})
add_library(hebbsim::sdk ALIAS hebbsim_sdk)
set_target_properties(hebbsim_sdk PROPERTIES OUTPUT_NAME hebbsim EXPORT_NAME sdk
                                             VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
target_include_directories(hebbsim_sdk PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(hebbsim_sdk PRIVATE -Wall -Wextra)
target_link_libraries(hebbsim_sdk PUBLIC Eigen3::Eigen PRIVATE yaml-cpp ${CMAKE_DL_LIBS})

# hebbsim::plugin: the entry point every plugin library carries (static, one copy each).
add_library(hebbsim_plugin STATIC ${CMAKE_CURRENT_SOURCE_DIR}/sdk/plugin_entry.cpp)
add_library(hebbsim::plugin ALIAS hebbsim_plugin)
set_target_properties(hebbsim_plugin PROPERTIES EXPORT_NAME plugin POSITION_INDEPENDENT_CODE ON)
target_compile_options(hebbsim_plugin PRIVATE -Wall -Wextra)
target_link_libraries(hebbsim_plugin PUBLIC hebbsim_sdk)

# libhebbsim_runtime: the simulator (plugin loader, scheduler, Simbody world, OSMesa
# renderer, videos, report, sweep, benchmarks). The executable and the tests link it;
# plugins never do.
file(GLOB_RECURSE runtime_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER runtime_sources EXCLUDE REGEX
     "/src/cli/|/src/render/(gl_renderer|gl_geometry|codecs)\\.cpp$|/src/record/(read_)?demos\\.cpp$|/src/teach/live_window\\.cpp$|/src/report/plot\\.cpp$")
add_library(hebbsim_runtime SHARED ${runtime_sources})
set_target_properties(hebbsim_runtime PROPERTIES CXX_VISIBILITY_PRESET default
                                                 VISIBILITY_INLINES_HIDDEN OFF)
target_include_directories(hebbsim_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src
                                           PRIVATE ${Simbody_INCLUDE_DIR})
target_compile_options(hebbsim_runtime PRIVATE -Wall -Wextra)
target_compile_definitions(hebbsim_runtime PRIVATE
  HEBBSIM_VERSION="${PROJECT_VERSION}"
  HEBBSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HEBBSIM_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/hebbsim"
  HEBBSIM_BUILD_LIB_DIR="${CMAKE_LIBRARY_OUTPUT_DIRECTORY}"
  HEBBSIM_BUILD_PLUGIN_DIR="${HEBBSIM_PLUGIN_OUTPUT_DIR}"
  HEBBSIM_INSTALL_PLUGIN_SUBDIR="hebbsim/plugins")
target_link_libraries(hebbsim_runtime
  PUBLIC hebbsim_sdk Boost::headers Boost::filesystem ${CMAKE_DL_LIBS}
  PRIVATE yaml-cpp fmt::fmt spdlog::spdlog nlohmann_json::nlohmann_json ${Simbody_LIBRARIES}
          opencv_core opencv_imgproc Threads::Threads PkgConfig::XXHASH)

# Loaded by the runtime when first used (src/module.hpp), so that a process pays for a heavy
# library only when it needs it: OSMesa and LLVM to render, OpenCV's codecs to write an image
# or a video, PLplot to draw a figure, HDF5 to record or replay demonstrations, SDL2 for the
# teaching window.
add_library(hebbsim_gl MODULE ${CMAKE_CURRENT_SOURCE_DIR}/src/render/gl_renderer.cpp
                              ${CMAKE_CURRENT_SOURCE_DIR}/src/render/gl_geometry.cpp)
add_library(hebbsim_codecs MODULE ${CMAKE_CURRENT_SOURCE_DIR}/src/render/codecs.cpp)
add_library(hebbsim_plot MODULE ${CMAKE_CURRENT_SOURCE_DIR}/src/report/plot.cpp)
add_library(hebbsim_demos MODULE ${CMAKE_CURRENT_SOURCE_DIR}/src/record/demos.cpp
                                 ${CMAKE_CURRENT_SOURCE_DIR}/src/record/read_demos.cpp)
add_library(hebbsim_teach MODULE ${CMAKE_CURRENT_SOURCE_DIR}/src/teach/live_window.cpp)
foreach(module hebbsim_gl hebbsim_codecs hebbsim_plot hebbsim_demos hebbsim_teach)
  target_include_directories(${module} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_options(${module} PRIVATE -Wall -Wextra)
endforeach()
add_dependencies(hebbsim_runtime hebbsim_gl hebbsim_codecs hebbsim_plot)
target_link_libraries(hebbsim_gl PRIVATE hebbsim_sdk PkgConfig::OSMesa)
target_link_libraries(hebbsim_codecs PRIVATE hebbsim_sdk ${OpenCV_LIBS})
target_link_libraries(hebbsim_plot PRIVATE PkgConfig::PLplot)
# These two use the runtime (observers, frames, the HUD); the runtime loads them, never links.
target_link_libraries(hebbsim_demos PRIVATE hebbsim_runtime nlohmann_json::nlohmann_json
                                            PkgConfig::HDF5)
target_link_libraries(hebbsim_teach PRIVATE hebbsim_runtime fmt::fmt SDL2::SDL2)

# The command line tool.
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
# MPI (optional, on when found): `mpirun -n N hebbsim sweep` shares a sweep between ranks.
set(MPI_CXX_SKIP_MPICXX ON)  # the C API; not the deprecated C++ bindings
find_package(MPI COMPONENTS CXX QUIET)
option(HEBBSIM_WITH_MPI "sweeps over MPI ranks" ${MPI_CXX_FOUND})
if(NOT HEBBSIM_WITH_MPI)
  list(FILTER cli_sources EXCLUDE REGEX "_mpi\\.cpp$")
endif()
add_executable(hebbsim_cli ${cli_sources})
set_target_properties(hebbsim_cli PROPERTIES OUTPUT_NAME hebbsim)
target_compile_options(hebbsim_cli PRIVATE -Wall -Wextra)
target_compile_definitions(hebbsim_cli PRIVATE HEBBSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(hebbsim_cli PRIVATE hebbsim_runtime CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
add_dependencies(hebbsim_cli hebbsim_demos hebbsim_teach)  # they link the runtime: not its dependencies
if(HEBBSIM_WITH_MPI)
  target_compile_definitions(hebbsim_cli PRIVATE HEBBSIM_WITH_MPI)
  target_link_libraries(hebbsim_cli PRIVATE MPI::MPI_CXX)
endif()
