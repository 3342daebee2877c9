# SPDX-License-Identifier: MIT
# A project that vendors polygrain with add_subdirectory (as FetchContent does). It must get the library target
# and nothing else: no polygrain tests, examples, benchmarks or install rules in the parent's build.
cmake_minimum_required(VERSION 3.21)
project(polygrain_add_subdirectory_consumer LANGUAGES CXX)

set(POLYGRAIN_SOURCE_DIR "" CACHE PATH "polygrain's source tree (set by polygrain's ctest)")
if(NOT EXISTS "${POLYGRAIN_SOURCE_DIR}/CMakeLists.txt")
  message(FATAL_ERROR "POLYGRAIN_SOURCE_DIR='${POLYGRAIN_SOURCE_DIR}' is not polygrain's source tree")
endif()

enable_testing() # before add_subdirectory, so that a test polygrain wrongly adds would be visible below
add_subdirectory("${POLYGRAIN_SOURCE_DIR}" polygrain-build)

foreach(_target IN ITEMS polygrain_tests)
  if(TARGET ${_target})
    message(FATAL_ERROR "add_subdirectory(polygrain) built polygrain's own target '${_target}'")
  endif()
endforeach()
get_property(_subdirs DIRECTORY "${POLYGRAIN_SOURCE_DIR}" PROPERTY SUBDIRECTORIES)
foreach(_dir IN LISTS _subdirs)
  if(_dir MATCHES "/(tests|examples|bench)(/|$)")
    message(FATAL_ERROR "add_subdirectory(polygrain) entered its development folder '${_dir}'")
  endif()
endforeach()
get_property(_tests DIRECTORY "${POLYGRAIN_SOURCE_DIR}" PROPERTY TESTS)
if(_tests)
  message(FATAL_ERROR "add_subdirectory(polygrain) registered tests: ${_tests}")
endif()
foreach(_option IN ITEMS POLYGRAIN_BUILD_TESTS POLYGRAIN_BUILD_EXAMPLES POLYGRAIN_BUILD_BENCHMARKS POLYGRAIN_INSTALL)
  if(${_option})
    message(FATAL_ERROR "${_option} defaults to ON for a subproject; expected OFF")
  endif()
endforeach()
if(NOT TARGET polygrain::polygrain)
  message(FATAL_ERROR "add_subdirectory(polygrain) did not define polygrain::polygrain")
endif()

add_executable(mass_properties_consumer main.cpp)
target_link_libraries(mass_properties_consumer PRIVATE polygrain::polygrain)
# polygrain's headers are not SYSTEM here, so a warning in them shows up in a user's -Wall build.
target_compile_options(mass_properties_consumer PRIVATE -Wall -Wextra -Wpedantic)
add_test(NAME add_subdirectory_consumer COMMAND mass_properties_consumer)
