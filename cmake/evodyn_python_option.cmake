# EVODYN_PYTHON: the Python module `evodyn` (python/), on by default when pybind11 is installed.
# Debian's python3-numpy and python3-pandas belong to /usr/bin/python3, so the module is built
# for that interpreter when it exists, not for whichever python3 comes first on PATH.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the evodyn module is built for")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
option(EVODYN_PYTHON "Build the Python module evodyn (needs pybind11-dev)" ${pybind11_FOUND})
if(EVODYN_PYTHON AND NOT pybind11_FOUND)
  message(FATAL_ERROR "EVODYN_PYTHON needs pybind11 (Debian: pybind11-dev python3-pybind11), or pass -DEVODYN_PYTHON=OFF")
elseif(NOT EVODYN_PYTHON)
  message(STATUS "evodyn: no Python module (pybind11 not found or EVODYN_PYTHON=OFF)")
endif()
