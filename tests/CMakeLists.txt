# Every tests/test_*.cpp is one GoogleTest program; its cases are often rows in
# tests/tables/ (HEBBSIM_TEST_TABLES), its plugins come from the build (HEBBSIM_PLUGIN_DIR).
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
include(GoogleTest)
foreach(src ${test_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${Simbody_INCLUDE_DIR})
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_compile_definitions(${name} PRIVATE
    HEBBSIM_TEST_TABLES="${CMAKE_CURRENT_SOURCE_DIR}/tables"
    HEBBSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HEBBSIM_BINARY_DIR="${PROJECT_BINARY_DIR}"
    HEBBSIM_EXE="$<TARGET_FILE:hebbsim_cli>")
  target_link_libraries(${name} PRIVATE hebbsim_runtime GTest::gtest_main yaml-cpp nlohmann_json::nlohmann_json
                        ${Simbody_LIBRARIES} ${OpenCV_LIBS})
  add_dependencies(${name} hebbsim_cli)
  # Named after the table rows (the parameter's value is not part of the name).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES
                       PROPERTIES TIMEOUT 600)  # a hang fails
endforeach()

# Test-only plugins (bad ABI, missing symbol, ...) live in tests/plugins.
add_subdirectory(plugins)

# The SDK as a third party sees it: install, build all of plugins/ and the example out of
# tree against the install, run with those builds.
add_test(NAME sdk_out_of_tree
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sdk_out_of_tree.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(sdk_out_of_tree PROPERTIES TIMEOUT 900)

# Every reader, library and writer goes through its door (files.hpp, library.hpp).
add_test(NAME doors COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/doors.sh ${PROJECT_SOURCE_DIR})

# Every shipped experiment and sweep file loads.
add_test(NAME shipped_configs
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/shipped_configs.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})

# scripts/teacher_profile.py on a hand-made run whose figures are known, and the paper's
# description of its demonstrations (thresholds) on a short run of each teacher.
add_test(NAME teacher_profile_figures
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/teacher_profile_test.py ${PROJECT_SOURCE_DIR})
add_test(NAME teacher_profile
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/teacher_profile.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})

# A person at the keyboard of `hebbsim teach`, under Xvfb with xdotool (skipped without them).
add_test(NAME teach_keyboard
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/teach_keyboard.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(teach_keyboard PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)

# scripts/slurm/ on a stand-in sbatch and srun: job arrays + gather, and srun over MPI ranks.
add_test(NAME slurm_scripts
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_scripts.sh ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
set_tests_properties(slurm_scripts PROPERTIES TIMEOUT 120)

# The Python module (HEBBSIM_PYTHON), with the python3 it was built for and the build tree's
# package: tests/python/test_hebbsim.py (datasets as robomimic reads them, recordings,
# rollouts, the Env, errors) and the behaviour-cloning example (skipped without PyTorch).
if(HEBBSIM_PYTHON)
  set(python_env PYTHONPATH=${PROJECT_BINARY_DIR}/python HEBBSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 HEBBSIM_BINARY_DIR=${PROJECT_BINARY_DIR})
  add_test(NAME python_module
           COMMAND ${CMAKE_COMMAND} -E env ${python_env}
                   ${Python_EXECUTABLE} -m unittest discover -s ${CMAKE_CURRENT_SOURCE_DIR}/python)
  add_test(NAME python_bc_example
           COMMAND ${CMAKE_COMMAND} -E env ${python_env}
                   ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/bc_example.py)
  set_tests_properties(python_module python_bc_example PROPERTIES TIMEOUT 300)
  set_tests_properties(python_bc_example PROPERTIES SKIP_RETURN_CODE 77)
endif()
