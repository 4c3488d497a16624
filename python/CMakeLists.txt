# The Python module (import hebbsim): python/hebbsim/ and the extension _hebbsim, put together
# in the build tree's python/ (PYTHONPATH=build/python) and installed into
# HEBBSIM_PYTHON_INSTALL_DIR. Debian's python3 and pybind11-dev (scripts/setup.sh).
pybind11_add_module(hebbsim_python MODULE module.cpp)
set_target_properties(hebbsim_python PROPERTIES
  OUTPUT_NAME _hebbsim
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/hebbsim
  INSTALL_RPATH "$ORIGIN/../../..")  # <prefix>/lib/python3/dist-packages/hebbsim -> <prefix>/lib
target_compile_options(hebbsim_python PRIVATE -Wall -Wextra)
target_link_libraries(hebbsim_python PRIVATE hebbsim_runtime)
add_dependencies(hebbsim_python hebbsim_demos)

file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hebbsim/*.py)
foreach(f ${package_files})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${PROJECT_BINARY_DIR}/python/hebbsim/${name} COPYONLY)
endforeach()

set(HEBBSIM_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages
    CACHE PATH "where `cmake --install` puts the hebbsim Python package")
install(TARGETS hebbsim_python LIBRARY DESTINATION ${HEBBSIM_PYTHON_INSTALL_DIR}/hebbsim)
install(FILES ${package_files} DESTINATION ${HEBBSIM_PYTHON_INSTALL_DIR}/hebbsim)
