# SPDX-License-Identifier: MIT
# cmake -DINCLUDE_DIR=<include dir> -P check_umbrella.cmake
# Fails when a public header under <include dir>/polygrain is not included by the umbrella header
# polygrain/polygrain.hpp, or when the umbrella includes a header that does not exist. Public means: every .hpp
# except those in a detail/ folder, the umbrella itself, the Boost.Geometry reference (geometry/boost_geometry*.hpp,
# heavy and used only as the test oracle and for generation; see the umbrella's comment) and the MPI executor (mpi/,
# the optional component that needs <mpi.h>).
cmake_minimum_required(VERSION 3.21)
if(NOT INCLUDE_DIR)
  message(FATAL_ERROR "check_umbrella.cmake: -DINCLUDE_DIR=... is required")
endif()
get_filename_component(INCLUDE_DIR "${INCLUDE_DIR}" ABSOLUTE)
set(_umbrella "${INCLUDE_DIR}/polygrain/polygrain.hpp")
if(NOT EXISTS "${_umbrella}")
  message(FATAL_ERROR "no umbrella header ${_umbrella}")
endif()

file(GLOB_RECURSE _headers RELATIVE "${INCLUDE_DIR}" "${INCLUDE_DIR}/polygrain/*.hpp")
list(SORT _headers)
set(_public)
foreach(_h IN LISTS _headers)
  if(_h MATCHES "/detail/" OR _h STREQUAL "polygrain/polygrain.hpp" OR _h MATCHES "^polygrain/geometry/boost_geometry" OR _h MATCHES "^polygrain/mpi/")
    continue()
  endif()
  list(APPEND _public "${_h}")
endforeach()

file(STRINGS "${_umbrella}" _lines REGEX "^#include \"polygrain/")
set(_included)
foreach(_line IN LISTS _lines)
  string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" _h "${_line}")
  list(APPEND _included "${_h}")
endforeach()

set(_errors 0)
foreach(_h IN LISTS _public)
  if(NOT _h IN_LIST _included)
    message(SEND_ERROR "missing from the umbrella header: ${_h}")
    math(EXPR _errors "${_errors} + 1")
  endif()
endforeach()
foreach(_h IN LISTS _included)
  if(NOT EXISTS "${INCLUDE_DIR}/${_h}")
    message(SEND_ERROR "the umbrella header includes ${_h}, which does not exist")
    math(EXPR _errors "${_errors} + 1")
  endif()
endforeach()
list(LENGTH _public _n_public)
message(STATUS "umbrella: ${_n_public} public headers checked, ${_errors} errors")
