# SPDX-License-Identifier: MIT
# Packaging tests: install polygrain into a stage folder, build a consumer that finds it with find_package,
# build a consumer that vendors it with add_subdirectory, and keep README.md's usage snippet equal to the
# compiled consumer. The consumers are separate CMake projects, built through `ctest --build-and-test`.
set(_stage ${PROJECT_BINARY_DIR}/package-stage)

add_test(NAME package.install
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSTAGE=${_stage} -DCONFIG=$<CONFIG>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_stage.cmake)
set_tests_properties(package.install PROPERTIES FIXTURES_SETUP polygrain_stage)

# What the consumers must build with: the same compiler, generator, build type and language standard.
set(_consumer_options -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
foreach(_var IN ITEMS CMAKE_BUILD_TYPE CMAKE_CXX_STANDARD)
  if(DEFINED ${_var} AND NOT "${${_var}}" STREQUAL "")
    list(APPEND _consumer_options -D${_var}=${${_var}})
  endif()
endforeach()
set(_build_and_test --build-generator ${CMAKE_GENERATOR} --build-makeprogram ${CMAKE_MAKE_PROGRAM}
                    --build-noclean)
if(CMAKE_GENERATOR_PLATFORM)
  list(APPEND _build_and_test --build-generator-platform ${CMAKE_GENERATOR_PLATFORM})
endif()

add_test(NAME package.find_package
         COMMAND ${CMAKE_CTEST_COMMAND}
                 --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/find_package ${CMAKE_CURRENT_BINARY_DIR}/find_package
                 ${_build_and_test} --build-config $<CONFIG>
                 --build-options ${_consumer_options} -DCMAKE_PREFIX_PATH=${_stage}
                                 -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
                 --test-command ${CMAKE_CTEST_COMMAND} --output-on-failure -C $<CONFIG>)
set_tests_properties(package.find_package PROPERTIES FIXTURES_REQUIRED polygrain_stage)

# examples/ is a CMake project of its own that finds polygrain like a user's project. Here a copy of it (so that no
# path into this repository resolves) is configured against the installed stage, and three of its examples are
# built and run at smoke fidelity: the two cheapest to compile (3 s and 6 s on 2 cores) and one on the shared state
# grid (common/, the protocol, the probes; 48 s). Not all of them: that is 7-8 CPU-minutes of compiling on top of each
# suite's in-tree build of the same examples, and scripts/reproduce.sh builds every one through this same path. Only
# where the examples are built at all (not in the sanitizer suite).
if(POLYGRAIN_BUILD_EXAMPLES)
  set(_examples_copy ${CMAKE_CURRENT_BINARY_DIR}/examples-copy)
  set(_examples_built table1_loading_modes fig02_contact_line fig07_young_modulus)
  add_test(NAME package.examples_copy
           COMMAND ${CMAKE_COMMAND} -DFROM=${PROJECT_SOURCE_DIR}/examples -DTO=${_examples_copy}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/copy_tree.cmake)
  set_tests_properties(package.examples_copy PROPERTIES FIXTURES_SETUP polygrain_examples_copy)
  set(_build_targets)
  foreach(_target IN LISTS _examples_built)
    list(APPEND _build_targets --build-target ${_target})
  endforeach()
  list(JOIN _examples_built "|" _examples_regex)
  add_test(NAME package.examples_standalone
           COMMAND ${CMAKE_CTEST_COMMAND}
                   --build-and-test ${_examples_copy} ${CMAKE_CURRENT_BINARY_DIR}/examples-build
                   ${_build_and_test} --build-config $<CONFIG> ${_build_targets}
                   --build-options ${_consumer_options} -DCMAKE_PREFIX_PATH=${_stage}
                                   -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
                   --test-command ${CMAKE_CTEST_COMMAND} --output-on-failure -C $<CONFIG> --no-tests=error
                                  -R "^example\\.(${_examples_regex})$")
  set_tests_properties(package.examples_standalone PROPERTIES
                       FIXTURES_REQUIRED "polygrain_stage;polygrain_examples_copy" TIMEOUT 900)
endif()

add_test(NAME package.add_subdirectory
         COMMAND ${CMAKE_CTEST_COMMAND}
                 --build-and-test ${CMAKE_CURRENT_SOURCE_DIR}/add_subdirectory
                                  ${CMAKE_CURRENT_BINARY_DIR}/add_subdirectory
                 ${_build_and_test} --build-config $<CONFIG>
                 --build-options ${_consumer_options} -DPOLYGRAIN_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                 --test-command ${CMAKE_CTEST_COMMAND} --output-on-failure -C $<CONFIG>)

add_test(NAME package.readme_snippet
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DREADME=${PROJECT_SOURCE_DIR}/README.md
                 -DREQUIRED=tests/package/find_package/main.cpp,tests/package/find_package/CMakeLists.txt
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_snippet.cmake)

# A source checkout works without CMake: the umbrella header and the README example compile with only -I include.
get_target_property(_eigen_include Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
list(GET _eigen_include 0 _eigen_include)
set(_std 17)
if(CMAKE_CXX_STANDARD)
  set(_std ${CMAKE_CXX_STANDARD})
endif()
add_test(NAME package.checkout
         COMMAND ${CMAKE_COMMAND} -DCOMPILER=${CMAKE_CXX_COMPILER} -DSTD=${_std} -DROOT=${PROJECT_SOURCE_DIR}
                 -DEIGEN_INCLUDE=${_eigen_include} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/checkout
                 -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_checkout_build.cmake)

# The umbrella header includes every public header; the fixture proves that the check can fail and what it says.
set(_umbrella_check ${CMAKE_CURRENT_SOURCE_DIR}/check_umbrella.cmake)
add_test(NAME package.umbrella_complete
         COMMAND ${CMAKE_COMMAND} -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include -P ${_umbrella_check})
add_test(NAME package.umbrella_catches_missing
         COMMAND ${CMAKE_COMMAND} -DINCLUDE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/umbrella_missing/include
                 -P ${_umbrella_check})
set_tests_properties(package.umbrella_catches_missing PROPERTIES PASS_REGULAR_EXPRESSION
  "missing from the umbrella header: polygrain/core/b.hpp.*includes polygrain/core/gone.hpp, which does not exist.*2 public headers checked, 2 errors")
