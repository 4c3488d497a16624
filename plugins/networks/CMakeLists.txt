# One library, two plugins: the predictive Hebbian network of the paper and its plain
# Hebbian baseline, the same network (common/) with another learning rule.
find_package(nlohmann_json 3 REQUIRED)
hebbsim_add_plugin(networks SOURCES
  predictive_hebbian/predictive_hebbian.cpp hebbian/hebbian.cpp
  common/associative_network.cpp common/network_params.cpp common/network_layout.cpp
  common/population_code.cpp common/afferent_input.cpp common/kernels.cpp
  common/weight_store.cpp common/decoder.cpp common/weight_files.cpp common/sidecar.cpp
  common/network_log.cpp common/weight_figures.cpp
  LIBRARIES nlohmann_json::nlohmann_json)
target_include_directories(hebbsim_networks PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
# No contraction into fused multiply-add, in the whole library: every kernel variant rounds
# the same way, and so does every other sum (the outputs are checked bit for bit).
target_compile_options(hebbsim_networks PRIVATE -ffp-contract=off)
