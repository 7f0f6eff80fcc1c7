# refinery_add_plugin(NAME SOURCES src... [LINK_LIBRARIES lib...] [OUTPUT_DIRECTORY dir]
#                     [ABI_VERSION n])
#
# Builds a Refinery plugin: a MODULE library named librefinery_<NAME>.so with hidden
# visibility (only the registrations and the ABI symbol are exported), linked against
# refinery::sdk, carrying the ABI version symbol the loader checks. In Refinery's own tree
# it lands in build/lib/refinery/plugins, where build/bin/refinery finds it; elsewhere in
# the caller's binary folder (or OUTPUT_DIRECTORY). ABI_VERSION overrides the version
# (only for tests of the loader's refusal).
#
# This file is used both in Refinery's own tree (sdk/cmake/) and installed next to
# RefineryConfig.cmake (<prefix>/lib/cmake/Refinery/), where find_package(Refinery) includes
# it; plugin_abi.cpp sits beside it there, in ../src here. In Refinery's tree a plugin is
# also installed to <prefix>/lib/refinery/plugins, where the installed core looks.
function(refinery_add_plugin name)
  cmake_parse_arguments(ARG "" "OUTPUT_DIRECTORY;ABI_VERSION" "SOURCES;LINK_LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "refinery_add_plugin(${name}): SOURCES is empty")
  endif()
  if(NOT TARGET refinery::sdk)
    message(FATAL_ERROR "refinery_add_plugin(${name}): no target refinery::sdk; call "
                        "find_package(Refinery REQUIRED) first")
  endif()
  # Resolved per call from this file's own folder (not a cache entry), so a project that
  # switches to another Refinery prefix never compiles a stale copy.
  set(sdk_abi_source "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/plugin_abi.cpp")
  if(NOT EXISTS "${sdk_abi_source}")
    set(sdk_abi_source "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/../src/plugin_abi.cpp")
  endif()
  set(abi_source "${sdk_abi_source}")
  if(DEFINED ARG_ABI_VERSION)
    # A per-target wrapper, so the override cannot leak into other plugins of this folder.
    set(abi_source "${CMAKE_CURRENT_BINARY_DIR}/${name}_plugin_abi.cpp")
    # file(CONFIGURE) rewrites it only when it changes, so a re-configure rebuilds nothing.
    file(CONFIGURE OUTPUT "${abi_source}" CONTENT
      "#define REFINERY_PLUGIN_ABI_OVERRIDE ${ARG_ABI_VERSION}\n#include \"${sdk_abi_source}\"\n")
  endif()
  add_library(${name} MODULE ${ARG_SOURCES} "${abi_source}")
  target_link_libraries(${name} PRIVATE refinery::sdk ${ARG_LINK_LIBRARIES})
  # GCC marks template statics (e.g. Boost's error categories) STB_GNU_UNIQUE, which makes a
  # library impossible to unload; a plugin must be released with its last object.
  target_compile_options(${name} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-gnu-unique>)
  set(in_tree_plugin OFF)
  if(ARG_OUTPUT_DIRECTORY)
    set(out "${ARG_OUTPUT_DIRECTORY}")
  elseif(DEFINED REFINERY_PLUGIN_OUTPUT_DIR AND PROJECT_NAME STREQUAL "Refinery")
    set(out "${REFINERY_PLUGIN_OUTPUT_DIR}")
    set(in_tree_plugin ON)
  else()
    set(out "${CMAKE_CURRENT_BINARY_DIR}")
  endif()
  set_target_properties(${name} PROPERTIES
    OUTPUT_NAME "refinery_${name}"
    PREFIX "lib"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY "${out}")
  if(in_tree_plugin)
    # Installed beside the core library's plugin folder; its RPATH reaches <prefix>/lib (the
    # core library and anything else installed there) relative to itself.
    set_target_properties(${name} PROPERTIES INSTALL_RPATH "$ORIGIN/../..")
    install(TARGETS ${name} LIBRARY DESTINATION "${REFINERY_PLUGIN_SUBDIR}")
    set_property(GLOBAL APPEND PROPERTY REFINERY_PLUGIN_TARGETS ${name})
  endif()
  if(COMMAND refinery_set_warnings)
    refinery_set_warnings(${name})
  endif()
endfunction()
