# Plugins that exist only to test the loader and the scheduler. They build into
# build/test_plugins, which is not on the default search path.
set(HEBBSIM_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/test_plugins)
unset(HEBBSIM_INSTALL_PLUGIN_DIR)
hebbsim_add_plugin(test_task SOURCES test_task/test_task.cpp)
hebbsim_add_plugin(misbehaving SOURCES misbehaving/misbehaving.cpp)
# Broken on purpose (tables/bad_plugins.csv): they write their own entry point.
foreach(broken bad_abi bad_contract bad_layout no_name null_create)
  add_library(hebbsim_${broken} MODULE ${broken}/${broken}.cpp)
  set_target_properties(hebbsim_${broken} PROPERTIES PREFIX "lib"
                        LIBRARY_OUTPUT_DIRECTORY ${HEBBSIM_PLUGIN_OUTPUT_DIR})
  target_link_libraries(hebbsim_${broken} PRIVATE hebbsim::sdk)
endforeach()
add_library(hebbsim_no_symbol MODULE no_symbol/no_symbol.cpp)
set_target_properties(hebbsim_no_symbol PROPERTIES PREFIX "lib"
                      LIBRARY_OUTPUT_DIRECTORY ${HEBBSIM_PLUGIN_OUTPUT_DIR})
# A file with the right name that is not a shared library at all.
file(WRITE ${PROJECT_BINARY_DIR}/test_plugins/libhebbsim_not_a_library.so "this is text, not an ELF file\n")
# A library that crashes as it is loaded, in a directory of its own: every scan of
# test_plugins would list it as refused.
add_library(hebbsim_crash_on_load MODULE crash_on_load/crash_on_load.cpp)
set_target_properties(hebbsim_crash_on_load PROPERTIES PREFIX "lib"
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/test_plugins_crash)
