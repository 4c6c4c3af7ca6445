# The Python module (python/) when python3-dev and pybind11 are there.
# numpy and pytest are Debian's packages, installed for the system's python3;
# another python3 earlier on PATH (pyenv, a virtualenv) need not have them,
# so /usr/bin/python3 is taken unless -DPython3_EXECUTABLE names another.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The python3 the module is built and tested for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  add_subdirectory(python)
else()
  message(STATUS "clothsim: no Python module (needs python3-dev and pybind11-dev: scripts/install-deps.sh)")
endif()
