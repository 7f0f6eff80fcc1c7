# Every folder here with a CMakeLists.txt is one plugin (or a few in one library); each
# builds a MODULE library with refinery_add_plugin() that nothing links against.
file(GLOB plugin_dirs LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
list(SORT plugin_dirs)
foreach(dir IN LISTS plugin_dirs)
  if(IS_DIRECTORY "${dir}" AND EXISTS "${dir}/CMakeLists.txt")
    add_subdirectory("${dir}")
  endif()
endforeach()

# Every plugin library of the tree, for what needs them all built (the tests, mainly).
add_custom_target(refinery_all_plugins)
get_property(refinery_plugin_targets GLOBAL PROPERTY REFINERY_PLUGIN_TARGETS)
if(refinery_plugin_targets)
  add_dependencies(refinery_all_plugins ${refinery_plugin_targets})
endif()
