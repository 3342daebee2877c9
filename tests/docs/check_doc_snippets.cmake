# SPDX-License-Identifier: MIT
# cmake -DROOT=<source dir> -P check_doc_snippets.cmake
# Fails unless every C++ block of ROOT/README.md and ROOT/docs/**/*.md carries a marker that says how it is
# compiled (doc_snippets.cmake lists them); prints the counts. The blocks themselves are built and run by the
# tests docs.snippet.<doc>_<k>, one per block, defined in tests/docs/CMakeLists.txt at configure time.
cmake_minimum_required(VERSION 3.21)
if(NOT ROOT)
  message(FATAL_ERROR "check_doc_snippets.cmake: -DROOT=<source dir> is required")
endif()
include(${CMAKE_CURRENT_LIST_DIR}/doc_snippets.cmake)
polygrain_scan_doc_snippets("${ROOT}")
foreach(_error IN LISTS POLYGRAIN_DOC_SNIPPET_ERRORS)
  message(SEND_ERROR "${_error}")
endforeach()
list(LENGTH POLYGRAIN_DOC_SNIPPET_ERRORS _errors)
message(STATUS "doc snippets: ${POLYGRAIN_DOC_SNIPPET_COUNTS}; ${_errors} errors")
