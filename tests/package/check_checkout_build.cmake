# SPDX-License-Identifier: MIT
# cmake -DCOMPILER=<c++> -DSTD=<17|20> -DROOT=<source dir> -DEIGEN_INCLUDE=<dir> -DOUT=<dir> -DVERSION=<x.y.z>
#       -P check_checkout_build.cmake
# A user's first try from a source checkout: compile with the bare compiler and only `-I <ROOT>/include` (plus
# Eigen's folder, a system dependency) — no CMake target, no generated header —, then run
#   checkout/version_main.cpp   the umbrella header; its version string must equal VERSION (project()'s);
#   find_package/main.cpp       the README's usage example, which checks its numbers itself.
cmake_minimum_required(VERSION 3.21)
foreach(_var IN ITEMS COMPILER STD ROOT EIGEN_INCLUDE OUT VERSION)
  if(NOT ${_var})
    message(FATAL_ERROR "check_checkout_build.cmake: -D${_var}=... is required")
  endif()
endforeach()
file(MAKE_DIRECTORY "${OUT}")

function(build_and_run name source out_var)
  set(_exe "${OUT}/${name}")
  execute_process(COMMAND "${COMPILER}" -std=c++${STD} -O1 -I "${ROOT}/include" -isystem "${EIGEN_INCLUDE}"
                          "${ROOT}/${source}" -o "${_exe}" -pthread
                  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "${source} does not compile with only -I ${ROOT}/include:\n${_out}${_err}")
  endif()
  execute_process(COMMAND "${_exe}" RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "${source}, built from the checkout, failed (exit ${_rc}):\n${_out}${_err}")
  endif()
  message(STATUS "${source}: ${_out}")
  set(${out_var} "${_out}" PARENT_SCOPE)
endfunction()

build_and_run(version tests/package/checkout/version_main.cpp _version_out)
if(NOT _version_out STREQUAL "polygrain ${VERSION}\n")
  message(FATAL_ERROR "the headers say '${_version_out}', CMake's project() says ${VERSION}")
endif()
build_and_run(readme tests/package/find_package/main.cpp _readme_out)
