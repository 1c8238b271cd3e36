# Finds what the Python module needs (a Python 3 interpreter with numpy,
# its development headers, pybind11) and sets CNDT_PYTHON_FOUND. The
# interpreter must import numpy (the module's arrays) for the tests to run:
# the first python3 on PATH that does is taken, then /usr/bin/python3, so a
# version manager's python3 without numpy does not hide Debian's.
set(CNDT_PYTHON_FOUND FALSE)
function(cndt_python_has_numpy exe result)
  execute_process(COMMAND "${exe}" -c "import numpy"
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(rc EQUAL 0)
    set(${result} TRUE PARENT_SCOPE)
  else()
    set(${result} FALSE PARENT_SCOPE)
  endif()
endfunction()

if(NOT Python3_EXECUTABLE)
  find_program(CNDT_PATH_PYTHON3 NAMES python3)
  mark_as_advanced(CNDT_PATH_PYTHON3)
  foreach(candidate ${CNDT_PATH_PYTHON3} /usr/bin/python3)
    if(EXISTS "${candidate}")
      cndt_python_has_numpy("${candidate}" ok)
      if(ok)
        set(Python3_EXECUTABLE "${candidate}" CACHE FILEPATH "Python 3 for the cndt_octomap module")
        break()
      endif()
    endif()
  endforeach()
endif()

find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(NOT Python3_FOUND)
  set(CNDT_PYTHON_SKIPPED "no Python 3 interpreter with numpy and development headers (Debian: python3-dev python3-numpy)")
  return()
endif()
cndt_python_has_numpy("${Python3_EXECUTABLE}" numpy_ok)
if(NOT numpy_ok)
  set(CNDT_PYTHON_SKIPPED "${Python3_EXECUTABLE} cannot import numpy (Debian: python3-numpy)")
  return()
endif()
# pybind11 finds the same interpreter through FindPython.
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  set(CNDT_PYTHON_SKIPPED "pybind11 not found (Debian: pybind11-dev python3-pybind11)")
  return()
endif()
set(CNDT_PYTHON_FOUND TRUE)
