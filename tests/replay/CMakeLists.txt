# The browser replay (`refinery run --html`, docs/viewer.md).
#
# replay_data_test: the page's data and parts, in C++ (no browser).
refinery_add_test(replay_data_test SOURCES replay_data_test.cpp
  LINK_LIBRARIES refinery_app nlohmann_json::nlohmann_json)

# The browser tests: Debian's Python (/usr/bin/python3, which sees python3-selenium and
# python3-pil; a python3 of pyenv or a venv would not), headless Chromium through
# chromedriver. Without them they skip (exit 77) after checking the page's data.
# Label `browser`: `ctest -L browser` runs them, `ctest -LE browser` leaves them out.
find_program(REFINERY_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH
             DOC "Debian's Python, for the browser tests")
if(NOT REFINERY_DEBIAN_PYTHON)
  message(STATUS "/usr/bin/python3 not found: the browser tests of the replay are not added")
  return()
endif()
foreach(scenario 1 5)
  set(name replay_browser_scenario${scenario})
  set(out "${PROJECT_BINARY_DIR}/tests/replay/scenario${scenario}")
  add_test(NAME ${name}
    COMMAND "${REFINERY_DEBIAN_PYTHON}" "${CMAKE_CURRENT_SOURCE_DIR}/browser_replay_test.py"
            --cli "$<TARGET_FILE:refinery>"
            --config "${PROJECT_SOURCE_DIR}/examples/pick_place/scenario${scenario}.yaml"
            --out "${out}" --screenshots "${out}/shot")
  set_tests_properties(${name} PROPERTIES LABELS browser SKIP_RETURN_CODE 77 TIMEOUT 120)
endforeach()
