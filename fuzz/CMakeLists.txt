# libFuzzer harnesses for every reader of hostile input: the experiment loader (extends:,
# --set), the scene loader, the .npy + sidecar reader, the run outputs that sweep and report
# read. Each is linked from the sources it exercises only. scripts/fuzz.sh builds and runs
# them (seed corpora in fuzz/corpus/).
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
