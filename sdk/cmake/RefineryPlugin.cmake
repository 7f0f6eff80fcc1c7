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
  add_library(${name} MODULE ${ARG_SOURCES} "${REFINERY_SDK_ABI_SOURCE}")
  target_link_libraries(${name} PRIVATE refinery::sdk ${ARG_LINK_LIBRARIES})
  if(DEFINED ARG_ABI_VERSION)
    set_source_files_properties("${REFINERY_SDK_ABI_SOURCE}" TARGET_DIRECTORY ${name}
      PROPERTIES COMPILE_DEFINITIONS "REFINERY_PLUGIN_ABI_OVERRIDE=${ARG_ABI_VERSION}")
  endif()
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
