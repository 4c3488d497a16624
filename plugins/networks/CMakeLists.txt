# One library, two plugins: the predictive Hebbian network of the paper and its plain
# Hebbian baseline, sharing the population code, the delay queue, the kernels and the
# weight store (common/).
find_package(nlohmann_json 3 REQUIRED)
hebbsim_add_plugin(networks SOURCES
  predictive_hebbian/predictive_hebbian.cpp hebbian/hebbian.cpp
  common/population_code.cpp common/kernels.cpp common/associative_network.cpp
  LIBRARIES nlohmann_json::nlohmann_json)
target_include_directories(hebbsim_networks PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
# No contraction into fused multiply-add: every kernel variant rounds the same way.
target_compile_options(hebbsim_networks PRIVATE -ffp-contract=off)
