# The Python that the tests and the bindings use, and pybind11 for the bindings (python/).
#
# ILPO_PYTHON: Debian's /usr/bin/python3 when it has h5py (what scripts/setup.sh installs), else
# the python3 on PATH; $ILPO_PYTHON overrides it at test time (tests/test_environment.h), as it
# does for the scripts (scripts/python_env.sh). The extension is built for this interpreter.
if(NOT ILPO_PYTHON)
  execute_process(COMMAND /usr/bin/python3 -c "import h5py" RESULT_VARIABLE _ilpo_h5py
                  OUTPUT_QUIET ERROR_QUIET)
  if(_ilpo_h5py EQUAL 0)
    set(_ilpo_python /usr/bin/python3)
  else()
    find_program(_ilpo_python NAMES python3)
  endif()
  set(ILPO_PYTHON "${_ilpo_python}" CACHE FILEPATH "Python with h5py, numpy, matplotlib for tests")
endif()

# ON by default; without Python's headers or pybind11 (Debian's python3-dev, pybind11-dev) the
# bindings are skipped with a note rather than failing the configuration: the C++ side never
# needs them.
option(ILPO_PYTHON_BINDINGS "Build the Python module `ilpo` (python/) when pybind11 is found" ON)
set(ILPO_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING
    "Where `cmake --install` puts the Python package ilpo, relative to the prefix")
set(ILPO_BUILD_PYTHON OFF)
if(ILPO_PYTHON_BINDINGS)
  if(NOT Python3_EXECUTABLE AND ILPO_PYTHON)
    set(Python3_EXECUTABLE "${ILPO_PYTHON}")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  if(Python3_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(ILPO_BUILD_PYTHON ON)
    # The extension is a shared object that links the static libraries: they must be
    # position-independent (no measurable cost on x86-64).
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  else()
    message(STATUS "ilpo: Python bindings skipped: no Python headers or pybind11 "
                   "(Debian packages python3-dev pybind11-dev; scripts/setup.sh installs them)")
  endif()
endif()
