# SPDX-License-Identifier: MIT
# cmake -DFROM=<folder> -DTO=<folder> -P copy_tree.cmake
# Replaces TO with a fresh copy of FROM (nothing of an earlier copy lingers). package.examples_standalone builds the
# copy of examples/, so that a path into polygrain's repository (../include, ../scripts) cannot resolve: the examples
# must build as a user's copy of them does, from the installed package alone.
cmake_minimum_required(VERSION 3.21)
foreach(_var IN ITEMS FROM TO)
  if(NOT ${_var})
    message(FATAL_ERROR "copy_tree.cmake: -D${_var}=... is required")
  endif()
endforeach()
if(NOT TO MATCHES "-copy$")
  message(FATAL_ERROR "copy_tree.cmake: refusing to replace '${TO}' (expected a .../<name>-copy folder)")
endif()
if(NOT IS_DIRECTORY "${FROM}")
  message(FATAL_ERROR "copy_tree.cmake: '${FROM}' is not a folder")
endif()
file(REMOVE_RECURSE "${TO}")
file(COPY "${FROM}/" DESTINATION "${TO}")
file(GLOB_RECURSE _files RELATIVE "${TO}" "${TO}/*")
list(LENGTH _files _count)
message(STATUS "copied ${FROM} to ${TO}: ${_count} files")
