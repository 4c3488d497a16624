# hebbsim_add_plugin(NAME SOURCES src... [LIBRARIES lib...])
# Builds the plugin library libhebbsim_NAME.so (the file name the loader scans for) from
# SOURCES; it may register any number of plugins (HEBBSIM_PLUGIN). The same call in tree
# and out of tree: it links hebbsim::plugin, the installed SDK's entry point.
# HEBBSIM_PLUGIN_OUTPUT_DIR, when set, is where the library lands; HEBBSIM_INSTALL_PLUGIN_DIR,
# when set, where it is installed.
function(hebbsim_add_plugin name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  set(target hebbsim_${name})
  add_library(${target} MODULE ${ARG_SOURCES})
  set_target_properties(${target} PROPERTIES PREFIX "lib" OUTPUT_NAME hebbsim_${name}
                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_compile_options(${target} PRIVATE -Wall -Wextra)
  target_link_libraries(${target} PRIVATE hebbsim::plugin ${ARG_LIBRARIES})
  if(DEFINED HEBBSIM_PLUGIN_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${HEBBSIM_PLUGIN_OUTPUT_DIR})
  endif()
  if(DEFINED HEBBSIM_INSTALL_PLUGIN_DIR)
    # Installed in <libdir>/hebbsim/plugins: libhebbsim is two directories up.
    set_target_properties(${target} PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
    install(TARGETS ${target} LIBRARY DESTINATION ${HEBBSIM_INSTALL_PLUGIN_DIR})
  endif()
endfunction()
