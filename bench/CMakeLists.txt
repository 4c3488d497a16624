# Google Benchmark programs: every bench/bench_*.cpp is one.
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${Simbody_INCLUDE_DIR})
  target_link_libraries(${name} PRIVATE hebbsim_runtime benchmark::benchmark_main)
endforeach()
