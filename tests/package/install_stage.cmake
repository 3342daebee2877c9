# SPDX-License-Identifier: MIT
# cmake -DBUILD_DIR=<polygrain build> -DSTAGE=<prefix> [-DCONFIG=<config>] -P install_stage.cmake
# Installs polygrain into an emptied stage prefix (so a header deleted from the tree cannot linger there and
# hide a broken consumer) and checks that the package files, and nothing of the development build, are there.
cmake_minimum_required(VERSION 3.21)
foreach(_var IN ITEMS BUILD_DIR STAGE)
  if(NOT ${_var})
    message(FATAL_ERROR "install_stage.cmake: -D${_var}=... is required")
  endif()
endforeach()
if(NOT STAGE MATCHES "package-stage$")
  message(FATAL_ERROR "install_stage.cmake: refusing to empty '${STAGE}' (expected a .../package-stage folder)")
endif()

file(REMOVE_RECURSE "${STAGE}")
set(_config)
if(CONFIG)
  set(_config --config "${CONFIG}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${STAGE}" ${_config}
                RESULT_VARIABLE _rc)
if(NOT _rc EQUAL 0)
  message(FATAL_ERROR "cmake --install ${BUILD_DIR} --prefix ${STAGE} failed: ${_rc}")
endif()

foreach(_file IN ITEMS include/polygrain/polygrain.hpp include/polygrain/version.hpp
                       include/polygrain/geometry/polygon.hpp share/cmake/polygrain/polygrainConfig.cmake
                       share/cmake/polygrain/polygrainConfigVersion.cmake share/cmake/polygrain/polygrainTargets.cmake
                       share/doc/polygrain/LICENSE)
  if(NOT EXISTS "${STAGE}/${_file}")
    message(FATAL_ERROR "the installed package lacks ${_file} (looked in ${STAGE})")
  endif()
endforeach()
# A header-only package: nothing compiled, nothing from tests/ or examples/.
file(GLOB_RECURSE _binaries RELATIVE "${STAGE}" "${STAGE}/bin/*" "${STAGE}/lib/*.a" "${STAGE}/lib/*.so*"
                                                "${STAGE}/include/*_test.cpp" "${STAGE}/include/catch.hpp")
if(_binaries)
  message(FATAL_ERROR "the installed package contains development files: ${_binaries}")
endif()
file(GLOB_RECURSE _headers RELATIVE "${STAGE}" "${STAGE}/include/*.hpp")
list(LENGTH _headers _count)
message(STATUS "staged polygrain in ${STAGE}: ${_count} headers")
