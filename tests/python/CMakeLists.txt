# The Python module's tests: pytest files run by Debian's interpreter (the one the module
# was built for), one ctest entry per file so that ctest -j runs them side by side; and
# the SDK's sampler conformance suite on the Python samplers of examples/python.
if(NOT REFINERY_BUILD_PYTHON)
  return()
endif()

set(python_env
  "PYTHONPATH=${REFINERY_PYTHON_BUILD_DIR}"
  "REFINERY_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "REFINERY_CLI=$<TARGET_FILE:refinery>"
  "REFINERY_BINARY_DIR=${PROJECT_BINARY_DIR}"
  # No __pycache__ in the source tree (tests/python, examples/python).
  "PYTHONDONTWRITEBYTECODE=1"
  # Only the build tree's plugins, whatever the environment of the caller says.
  "REFINERY_PLUGIN_PATH=")
file(GLOB python_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(test_file IN LISTS python_tests)
  get_filename_component(name "${test_file}" NAME_WE)
  add_test(NAME python_${name}
    COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${test_file}"
    WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
  set_tests_properties(python_${name} PROPERTIES ENVIRONMENT "${python_env}" LABELS python
    TIMEOUT 300)
endforeach()

refinery_add_test(python_sampler_conformance_test
  SOURCES python_sampler_conformance_test.cpp
  LINK_LIBRARIES refinery_python_support refinery::sdk pybind11::embed)
target_compile_definitions(python_sampler_conformance_test PRIVATE
  REFINERY_PYTHON_BUILD_DIR="${REFINERY_PYTHON_BUILD_DIR}")
add_dependencies(python_sampler_conformance_test refinery_python)
# pybind11's namespace is hidden; what holds its objects must be too.
set_target_properties(python_sampler_conformance_test PROPERTIES CXX_VISIBILITY_PRESET hidden)
