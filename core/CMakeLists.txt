# libhebbsim_core: the framework (config, plugin runtime, scheduler, world, renderer),
# shared so that plugins and the hebbsim executable use one copy of it.
file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(FILTER core_sources EXCLUDE REGEX "/src/cli/")

add_library(hebbsim_core SHARED ${core_sources})
set_target_properties(hebbsim_core PROPERTIES CXX_VISIBILITY_PRESET default VISIBILITY_INLINES_HIDDEN OFF
                                              OUTPUT_NAME hebbsim)
target_include_directories(hebbsim_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${Simbody_INCLUDE_DIR})
target_compile_options(hebbsim_core PRIVATE -Wall -Wextra)
target_compile_definitions(hebbsim_core PRIVATE
  HEBBSIM_VERSION="${PROJECT_VERSION}"
  HEBBSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HEBBSIM_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/hebbsim"
  HEBBSIM_BUILD_PLUGIN_DIR="${HEBBSIM_PLUGIN_OUTPUT_DIR}"
  HEBBSIM_INSTALL_PLUGIN_DIR="${CMAKE_INSTALL_FULL_LIBDIR}/hebbsim/plugins")
target_link_libraries(hebbsim_core
  PUBLIC Eigen3::Eigen Boost::headers Boost::filesystem ${CMAKE_DL_LIBS}
  PRIVATE yaml-cpp fmt::fmt spdlog::spdlog nlohmann_json::nlohmann_json ${Simbody_LIBRARIES}
          ${OpenCV_LIBS} PkgConfig::OSMesa PkgConfig::PLplot Threads::Threads)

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
target_include_directories(hebbsim_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_options(hebbsim_cli PRIVATE -Wall -Wextra)
target_compile_definitions(hebbsim_cli PRIVATE HEBBSIM_VERSION="${PROJECT_VERSION}")
target_link_libraries(hebbsim_cli PRIVATE hebbsim_core CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
if(HEBBSIM_WITH_MPI)
  target_compile_definitions(hebbsim_cli PRIVATE HEBBSIM_WITH_MPI)
  target_link_libraries(hebbsim_cli PRIVATE MPI::MPI_CXX)
endif()
