# SPDX-License-Identifier: MIT
# cmake -DCANDIDATES=<python>|<python>... -DSCRIPT=read_vtk_files.py -P run_reader.cmake -- <script arguments>
# Runs SCRIPT with the first candidate interpreter that can import VTK's legacy reader; fails naming what is missing
# when none can. The search happens when the test runs, so installing python3-vtk9 needs no new cmake run.
set(_args)
set(_after_separator FALSE)
foreach(_i RANGE ${CMAKE_ARGC})
  if(_after_separator AND DEFINED CMAKE_ARGV${_i})
    list(APPEND _args "${CMAKE_ARGV${_i}}")
  elseif("${CMAKE_ARGV${_i}}" STREQUAL "--")
    set(_after_separator TRUE)
  endif()
endforeach()

string(REPLACE "|" ";" _candidates "${CANDIDATES}")
set(_python "")
set(_tried "")
foreach(_candidate IN LISTS _candidates)
  if(NOT EXISTS "${_candidate}")
    string(APPEND _tried "\n  ${_candidate}: does not exist")
    continue()
  endif()
  execute_process(COMMAND "${_candidate}" -c "import vtkmodules.vtkIOLegacy"
                  RESULT_VARIABLE _rc OUTPUT_QUIET ERROR_VARIABLE _error)
  if(_rc EQUAL 0)
    set(_python "${_candidate}")
    break()
  endif()
  string(REGEX REPLACE ".*\n([^\n]+)\n*$" "\\1" _error "${_error}")
  string(APPEND _tried "\n  ${_candidate}: ${_error}")
endforeach()

if(NOT _python)
  message(FATAL_ERROR
    "VTK's Python reader is missing: no candidate interpreter can import vtkmodules.vtkIOLegacy.${_tried}\n"
    "Install it: `apt-get install python3-vtk9` on Debian (scripts/test.sh does this), or set -DPOLYGRAIN_PYTHON=<an "
    "interpreter with VTK>; or configure with -DPOLYGRAIN_VTK_READER_TEST=OFF to leave this test out.")
endif()

message(STATUS "reading with VTK through ${_python}")
execute_process(COMMAND "${_python}" "${SCRIPT}" ${_args} RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "read_vtk_files.py failed (exit code ${_rc}): see the MISMATCH line above")
endif()
