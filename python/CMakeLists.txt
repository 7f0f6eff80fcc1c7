# The Python module `refinery`: the package folder python/refinery (pure Python) and the
# pybind11 extension refinery._refinery, assembled in build/python so that
# `PYTHONPATH=build/python python3 -c "import refinery"` works from the build tree, and
# installed into <prefix>/lib/python3.X/site-packages.
#
# The interpreter and pybind11 are found by cmake/RefineryPython.cmake (at the top level, so
# that tests/python sees pybind11::embed too).

set(REFINERY_PYTHON_BUILD_DIR "${PROJECT_BINARY_DIR}/python" CACHE INTERNAL "")
set(REFINERY_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
    CACHE STRING "Where `cmake --install` puts the package `refinery`, relative to the prefix")

# The adapters between Python objects and the C++ interfaces (samplers, YAML, Ctrl-C),
# shared by the extension and by the C++ test that runs the SDK's sampler conformance
# suite on a Python sampler.
add_library(refinery_python_support STATIC
  src/python_sampler.cpp src/yaml_python.cpp src/interrupt.cpp src/sample_context.cpp)
target_include_directories(refinery_python_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/src")
target_link_libraries(refinery_python_support PUBLIC refinery::core pybind11::headers Python3::Module)
set_target_properties(refinery_python_support PROPERTIES CXX_VISIBILITY_PRESET hidden)
refinery_set_warnings(refinery_python_support)

pybind11_add_module(refinery_python MODULE src/module.cpp src/bind_run.cpp src/bind_robot.cpp
  src/bind_motion.cpp)
target_link_libraries(refinery_python PRIVATE refinery_python_support refinery::core refinery_app
  nlohmann_json::nlohmann_json)
refinery_set_warnings(refinery_python)
set_target_properties(refinery_python PROPERTIES
  OUTPUT_NAME _refinery
  LIBRARY_OUTPUT_DIRECTORY "${REFINERY_PYTHON_BUILD_DIR}/refinery"
  # Installed at <prefix>/lib/python3.X/site-packages/refinery/: librefinery_core is in <prefix>/lib.
  INSTALL_RPATH "$ORIGIN/../../..")
# The plugins are found beside librefinery_core, as for the CLI: building the module
# builds them too.
add_dependencies(refinery_python refinery_all_plugins)

# The pure-Python part, copied beside the extension (a copy, not a link: the build tree
# must be self-contained like an install).
file(GLOB REFINERY_PYTHON_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/refinery/*.py")
set(copied "")
foreach(source IN LISTS REFINERY_PYTHON_SOURCES)
  get_filename_component(name "${source}" NAME)
  set(target_file "${REFINERY_PYTHON_BUILD_DIR}/refinery/${name}")
  add_custom_command(OUTPUT "${target_file}"
    COMMAND ${CMAKE_COMMAND} -E copy_if_different "${source}" "${target_file}"
    DEPENDS "${source}" COMMENT "python/refinery/${name}")
  list(APPEND copied "${target_file}")
endforeach()
add_custom_target(refinery_python_sources ALL DEPENDS ${copied})
add_dependencies(refinery_python refinery_python_sources)

install(TARGETS refinery_python LIBRARY DESTINATION "${REFINERY_PYTHON_INSTALL_DIR}/refinery")
install(FILES ${REFINERY_PYTHON_SOURCES} DESTINATION "${REFINERY_PYTHON_INSTALL_DIR}/refinery")
