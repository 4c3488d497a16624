# Plugins that exist only to test the loader and the scheduler. They build into
# build/test_plugins, which is not on the default search path.
set(HEBBSIM_PLUGIN_OUTPUT_DIR ${PROJECT_BINARY_DIR}/test_plugins)
unset(HEBBSIM_INSTALL_PLUGIN_DIR)
hebbsim_add_plugin(test_task SOURCES test_task/test_task.cpp)
hebbsim_add_plugin(bad_abi SOURCES bad_abi/bad_abi.cpp)
hebbsim_add_plugin(no_symbol SOURCES no_symbol/no_symbol.cpp)
# A file with the right name that is not a shared library at all.
file(WRITE ${PROJECT_BINARY_DIR}/test_plugins/libhebbsim_not_a_library.so "this is text, not an ELF file\n")
