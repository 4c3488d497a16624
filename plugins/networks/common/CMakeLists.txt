# Code shared by the network plugins (population code, delay queue, kernels, the two-network
# plugin class): a static library, position-independent so it links into plugin modules.
add_library(hebbsim_network_common STATIC
  population_code.cpp kernels.cpp associative_network.cpp)
set_target_properties(hebbsim_network_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(hebbsim_network_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# No contraction into fused multiply-add: every kernel variant rounds the same way.
target_compile_options(hebbsim_network_common PRIVATE -Wall -Wextra -ffp-contract=off)
target_link_libraries(hebbsim_network_common PUBLIC hebbsim_core PRIVATE nlohmann_json::nlohmann_json)
