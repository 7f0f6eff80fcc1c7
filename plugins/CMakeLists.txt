# Every folder here with a CMakeLists.txt is one plugin (or a few in one library); each
# builds a MODULE library with refinery_add_plugin() that nothing links against.
# refinery_add_plugin_objects(NAME SOURCES src... [INCLUDE_DIR dir] [LINK_LIBRARIES lib...])
# The code of a plugin but its registration, as an OBJECT library that the plugin module,
# other plugins built on it and the tests link directly; compiled as the module is (hidden
# visibility, position-independent, no GNU unique symbols, which would pin the module).
function(refinery_add_plugin_objects name)
  cmake_parse_arguments(ARG "" "INCLUDE_DIR" "SOURCES;LINK_LIBRARIES" ${ARGN})
  add_library(${name} OBJECT ${ARG_SOURCES})
  if(ARG_INCLUDE_DIR)
    target_include_directories(${name} PUBLIC "${ARG_INCLUDE_DIR}")
  endif()
  target_link_libraries(${name} PUBLIC refinery::core ${ARG_LINK_LIBRARIES})
  set_target_properties(${name} PROPERTIES
    POSITION_INDEPENDENT_CODE ON
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  target_compile_options(${name} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-gnu-unique>)
  refinery_set_warnings(${name})
endfunction()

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
