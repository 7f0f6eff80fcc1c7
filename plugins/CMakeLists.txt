# Every folder here with a CMakeLists.txt is one plugin (or a few in one library); each
# builds a MODULE library with refinery_add_plugin() that nothing links against.
file(GLOB plugin_dirs LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
list(SORT plugin_dirs)
foreach(dir IN LISTS plugin_dirs)
  if(IS_DIRECTORY "${dir}" AND EXISTS "${dir}/CMakeLists.txt")
    add_subdirectory("${dir}")
  endif()
endforeach()
