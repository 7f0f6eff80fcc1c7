# Python and pybind11 for the module in python/ (included from the top level when
# REFINERY_BUILD_PYTHON is on, so that its imported targets are seen everywhere).
#
# Debian's interpreter is the one with numpy, pybind11 and pytest (python3-numpy,
# pybind11-dev, python3-pytest): prefer /usr/bin/python3 over whatever python3 comes
# first on PATH (a pyenv or a venv would not see those packages). -DPython3_EXECUTABLE=...
# chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
endif()
# Development.Embed: the C++ test that runs the SDK's sampler suite on a Python sampler
# embeds the interpreter.
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module Development.Embed)
# With Python3_FOUND set, pybind11's config uses this Python (its FindPython mode).
find_package(pybind11 2.6 CONFIG REQUIRED)

