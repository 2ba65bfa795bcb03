# umbra (Python): the extension module umbra._core (pybind11) and the
# pure-Python package around it, assembled in <build>/python/umbra so that
# `PYTHONPATH=<build>/python python3 -c "import umbra"` works after the build.
#
# The interpreter: -DPython_EXECUTABLE=..., else the first of `python3` on PATH
# and /usr/bin/python3 that imports numpy (Debian's python3-numpy serves
# /usr/bin/python3; a pyenv or venv python3 earlier on PATH may lack it).
if(NOT DEFINED Python_EXECUTABLE)
  find_program(umbra_path_python3 NAMES python3 NO_CACHE)
  foreach(candidate IN ITEMS ${umbra_path_python3} /usr/bin/python3)
    execute_process(COMMAND ${candidate} -c "import numpy" RESULT_VARIABLE numpy_missing
                    OUTPUT_QUIET ERROR_QUIET)
    if(numpy_missing EQUAL 0)
      set(Python_EXECUTABLE ${candidate} CACHE FILEPATH "The Python of umbra's package and its tests")
      break()
    endif()
  endforeach()
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

pybind11_add_module(umbra_python MODULE
  src/module.cc
  src/json_to_python.cc
  src/scenario_bindings.cc
  src/evaluate_bindings.cc
  src/simulate_bindings.cc
)
set(UMBRA_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
set_target_properties(umbra_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${UMBRA_PYTHON_DIR}/umbra)
target_link_libraries(umbra_python PRIVATE umbra::core umbra::report nlohmann_json::nlohmann_json)

set(umbra_python_sources __init__.py evaluation.py run.py plot.py)
foreach(file IN LISTS umbra_python_sources)
  configure_file(umbra/${file} ${UMBRA_PYTHON_DIR}/umbra/${file} COPYONLY)
endforeach()
# Which interpreter the module is for, so that a wrong one gets a clear error,
# and where that interpreter's numpy lives: another python3 of the same
# version (a pyenv shim ahead of /usr/bin/python3) may borrow it.
execute_process(
  COMMAND ${Python_EXECUTABLE} -c "import numpy, os; print(os.path.dirname(os.path.dirname(numpy.__file__)))"
  OUTPUT_VARIABLE umbra_numpy_site OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
file(WRITE ${UMBRA_PYTHON_DIR}/umbra/_build.py
  "PYTHON_BUILT_FOR = \"${Python_EXECUTABLE} (Python ${Python_VERSION})\"\n"
  "PYTHON_VERSION = (${Python_VERSION_MAJOR}, ${Python_VERSION_MINOR})\n"
  "NUMPY_SITE = \"${umbra_numpy_site}\"\n")

# `cmake --install`: into the interpreter's version-specific site directory
# under the prefix (/usr/local/lib/python3.11/dist-packages on Debian 12).
set(UMBRA_PYTHON_INSTALL_DIR
  lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages
  CACHE STRING "Where `cmake --install` puts the umbra package, relative to the prefix")
install(TARGETS umbra_python LIBRARY DESTINATION ${UMBRA_PYTHON_INSTALL_DIR}/umbra)
list(TRANSFORM umbra_python_sources PREPEND umbra/)
install(FILES ${umbra_python_sources} ${UMBRA_PYTHON_DIR}/umbra/_build.py
        DESTINATION ${UMBRA_PYTHON_INSTALL_DIR}/umbra)
