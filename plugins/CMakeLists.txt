# Every folder plugins/<kind>/<name>/ with a CMakeLists.txt is one plugin.
file(GLOB plugin_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*/*)
list(SORT plugin_dirs)
foreach(dir ${plugin_dirs})
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
