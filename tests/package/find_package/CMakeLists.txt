# SPDX-License-Identifier: MIT
# A project outside polygrain's source tree that uses the *installed* package: ctest builds it against the
# stage prefix written by package.install (tests/package/CMakeLists.txt). The lines between the readme-snippet
# markers are README.md's CMake usage, checked by package.readme_snippet.
cmake_minimum_required(VERSION 3.21)
project(polygrain_find_package_consumer LANGUAGES CXX)

# [readme-snippet]
find_package(polygrain 0.1 CONFIG REQUIRED)
add_executable(app main.cpp)
target_link_libraries(app PRIVATE polygrain::polygrain)
# [readme-snippet-end]

# The headers must come from the prefix that holds the package config (share/cmake/polygrain -> ../../..),
# never from a source or build tree that happens to be on the include path.
get_filename_component(_prefix "${polygrain_DIR}/../../.." ABSOLUTE)
get_target_property(_includes polygrain::polygrain INTERFACE_INCLUDE_DIRECTORIES)
foreach(_dir IN LISTS _includes)
  get_filename_component(_dir "${_dir}" ABSOLUTE)
  string(FIND "${_dir}" "${_prefix}/" _at)
  if(NOT _at EQUAL 0)
    message(FATAL_ERROR "polygrain::polygrain includes '${_dir}', outside its install prefix '${_prefix}'")
  endif()
endforeach()
if(NOT polygrain_VERSION VERSION_EQUAL "0.1.0")
  message(FATAL_ERROR "expected polygrain 0.1.0, found '${polygrain_VERSION}' in ${polygrain_DIR}")
endif()

# 0.x: SameMinorVersion, so a request for another minor version must be refused. In a function, so that the
# failed search leaves the variables of the successful one alone; it does reset the cache entry polygrain_DIR,
# which is put back.
function(expect_version_refused version)
  set(_found_dir "${polygrain_DIR}")
  find_package(polygrain ${version} CONFIG QUIET)
  set(_accepted "${polygrain_FOUND}")
  set(polygrain_DIR "${_found_dir}" CACHE PATH "The directory containing a CMake configuration file for polygrain."
      FORCE)
  if(_accepted)
    message(FATAL_ERROR "find_package(polygrain ${version}) accepted version ${polygrain_VERSION}")
  endif()
endfunction()
expect_version_refused(0.2)
expect_version_refused(1.0)

# The headers are SYSTEM for an imported target, so this polices the snippet itself. maybe-uninitialized stays a
# warning: g++ 12 -O2 reports it inside Eigen, inlined from polygrain's convex_clipper (a false positive).
target_compile_options(app PRIVATE -Wall -Wextra -Wpedantic -Werror -Wno-error=maybe-uninitialized)
message(STATUS "polygrain ${polygrain_VERSION} from ${polygrain_DIR}")

enable_testing()
add_test(NAME find_package_consumer COMMAND app)
