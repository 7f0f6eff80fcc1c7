# refinery_add_plugin(NAME SOURCES src... [LINK_LIBRARIES lib...] [OUTPUT_DIRECTORY dir]
#                     [ABI_VERSION n])
#
# Builds a Refinery plugin: a MODULE library named librefinery_<NAME>.so with hidden
# visibility (only the registrations and the ABI symbol are exported), linked against
# refinery::sdk, carrying the ABI version symbol the loader checks. In Refinery's own tree
# it lands in build/lib/refinery/plugins, where build/bin/refinery finds it; elsewhere in
# the caller's binary folder (or OUTPUT_DIRECTORY). ABI_VERSION overrides the version
# (only for tests of the loader's refusal).
if(NOT DEFINED REFINERY_SDK_ABI_SOURCE)
  if(EXISTS "${CMAKE_CURRENT_LIST_DIR}/plugin_abi.cpp")
    set(REFINERY_SDK_ABI_SOURCE "${CMAKE_CURRENT_LIST_DIR}/plugin_abi.cpp")
  else()
    set(REFINERY_SDK_ABI_SOURCE "${CMAKE_CURRENT_LIST_DIR}/../src/plugin_abi.cpp")
  endif()
endif()
set(REFINERY_SDK_ABI_SOURCE "${REFINERY_SDK_ABI_SOURCE}" CACHE INTERNAL "")

function(refinery_add_plugin name)
  cmake_parse_arguments(ARG "" "OUTPUT_DIRECTORY;ABI_VERSION" "SOURCES;LINK_LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "refinery_add_plugin(${name}): SOURCES is empty")
  endif()
  set(abi_source "${REFINERY_SDK_ABI_SOURCE}")
  if(DEFINED ARG_ABI_VERSION)
    # A per-target wrapper, so the override cannot leak into other plugins of this folder.
    set(abi_source "${CMAKE_CURRENT_BINARY_DIR}/${name}_plugin_abi.cpp")
    file(WRITE "${abi_source}"
      "#define REFINERY_PLUGIN_ABI_OVERRIDE ${ARG_ABI_VERSION}\n#include \"${REFINERY_SDK_ABI_SOURCE}\"\n")
  endif()
  add_library(${name} MODULE ${ARG_SOURCES} "${abi_source}")
  target_link_libraries(${name} PRIVATE refinery::sdk ${ARG_LINK_LIBRARIES})
  # GCC marks template statics (e.g. Boost's error categories) STB_GNU_UNIQUE, which makes a
  # library impossible to unload; a plugin must be released with its last object.
  target_compile_options(${name} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-gnu-unique>)
  if(ARG_OUTPUT_DIRECTORY)
    set(out "${ARG_OUTPUT_DIRECTORY}")
  elseif(DEFINED REFINERY_PLUGIN_OUTPUT_DIR AND PROJECT_NAME STREQUAL "Refinery")
    set(out "${REFINERY_PLUGIN_OUTPUT_DIR}")
  else()
    set(out "${CMAKE_CURRENT_BINARY_DIR}")
  endif()
  set_target_properties(${name} PROPERTIES
    OUTPUT_NAME "refinery_${name}"
    PREFIX "lib"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY "${out}")
  if(COMMAND refinery_set_warnings)
    refinery_set_warnings(${name})
  endif()
endfunction()
