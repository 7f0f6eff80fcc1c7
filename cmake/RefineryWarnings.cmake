# refinery_set_warnings(TARGET): the warning flags for Refinery's own code. Third-party
# headers come in as SYSTEM includes, so -Werror (REFINERY_WERROR, on in CI) judges only ours.
function(refinery_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(REFINERY_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
