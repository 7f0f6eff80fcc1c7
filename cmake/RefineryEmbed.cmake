# refinery_embed_text(OUTPUT_VAR FILE path SYMBOL name)
#
# Generates a source file in the binary folder that defines
#   namespace refinery { extern const char* const NAME; }
# holding the text of FILE, and sets OUTPUT_VAR to its path (add it to a target's sources).
# A domain's PDDL and the default config are built in this way, so that they hold
# wherever the library is installed. Re-configures when FILE changes.
function(refinery_embed_text output_var)
  cmake_parse_arguments(ARG "" "FILE;SYMBOL" "" ${ARGN})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${ARG_FILE}")
  file(READ "${ARG_FILE}" text)
  set(out "${CMAKE_CURRENT_BINARY_DIR}/${ARG_SYMBOL}.cpp")
  file(CONFIGURE OUTPUT "${out}" CONTENT
"// Generated from ${ARG_FILE} by refinery_embed_text (cmake/RefineryEmbed.cmake): do not edit.
namespace refinery {
extern const char* const ${ARG_SYMBOL};
const char* const ${ARG_SYMBOL} = R\"refinery_text(${text})refinery_text\";
}  // namespace refinery
" @ONLY)
  set(${output_var} "${out}" PARENT_SCOPE)
endfunction()
