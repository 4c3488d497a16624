# libFuzzer harnesses for every reader of hostile input: the experiment loader (extends:,
# --set), the scene loader, the .npy + sidecar reader, the run outputs that sweep and report
# read, the dataset reader (whole, and its parent's side alone), the device trace parser (and the
# teach session above its rows),
# the grid expander. Each is linked from the sources it exercises only. scripts/fuzz.sh
# builds and runs them (seed corpora in fuzz/corpus/).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HEBBSIM_FUZZ needs clang (CXX=clang++)")
endif()
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -g -O1)
set(core ${PROJECT_SOURCE_DIR}/core)
set(sdk_sources ${core}/sdk/config.cpp ${core}/sdk/files.cpp)
function(hebbsim_fuzzer name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_include_directories(${name} PRIVATE ${core}/include ${core}/src)
  target_compile_options(${name} PRIVATE ${fuzz_flags} -Wall -Wextra)
  target_link_options(${name} PRIVATE ${fuzz_flags})
  target_link_libraries(${name} PRIVATE yaml-cpp Eigen3::Eigen nlohmann_json::nlohmann_json)
endfunction()
hebbsim_fuzzer(fuzz_experiment ${sdk_sources})
hebbsim_fuzzer(fuzz_scene ${sdk_sources} ${core}/src/world/scene.cpp)
hebbsim_fuzzer(fuzz_weights ${sdk_sources} ${core}/sdk/npy.cpp
               ${PROJECT_SOURCE_DIR}/plugins/networks/common/sidecar.cpp)
target_include_directories(fuzz_weights PRIVATE ${PROJECT_SOURCE_DIR}/plugins/networks/common)
hebbsim_fuzzer(fuzz_run_outputs ${sdk_sources} ${core}/src/run_dir.cpp ${core}/src/report/csv.cpp)
target_link_libraries(fuzz_run_outputs PRIVATE PkgConfig::XXHASH)
hebbsim_fuzzer(fuzz_trace ${sdk_sources} ${PROJECT_SOURCE_DIR}/plugins/sensors/device/trace_format.cpp
               ${core}/src/teach/session_trace.cpp)
target_include_directories(fuzz_trace PRIVATE ${PROJECT_SOURCE_DIR}/plugins/sensors/device)
target_link_libraries(fuzz_trace PRIVATE fmt::fmt)
hebbsim_fuzzer(fuzz_grid ${sdk_sources} ${core}/src/grid.cpp)
target_link_libraries(fuzz_grid PRIVATE fmt::fmt)
set(demos_parent ${sdk_sources} ${core}/sdk/library.cpp ${core}/src/module.cpp
                 ${core}/src/record/load_demos.cpp ${core}/src/record/demo_stream.cpp)
hebbsim_fuzzer(fuzz_demo_stream ${demos_parent})
hebbsim_fuzzer(fuzz_demos ${demos_parent})
foreach(h fuzz_demo_stream fuzz_demos)
  target_link_libraries(${h} PRIVATE fmt::fmt ${CMAKE_DL_LIBS})
endforeach()
# The module the dataset reader's child runs, beside the harness (as the runtime's modules
# are beside it): the reading side only. Not instrumented, as libhdf5 is not: the child is
# the sandbox, and what it sends back is checked by the harness's own (instrumented) code.
add_library(fuzz_demos_module MODULE ${core}/src/record/read_demos.cpp
                                     ${core}/src/record/demo_stream.cpp ${sdk_sources})
set_target_properties(fuzz_demos_module PROPERTIES OUTPUT_NAME hebbsim_demos PREFIX lib
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
target_include_directories(fuzz_demos_module PRIVATE ${core}/include ${core}/src)
target_compile_options(fuzz_demos_module PRIVATE -O2)
target_link_libraries(fuzz_demos_module PRIVATE PkgConfig::HDF5 yaml-cpp)
add_dependencies(fuzz_demos fuzz_demos_module)
