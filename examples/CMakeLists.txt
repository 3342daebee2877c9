# SPDX-License-Identifier: MIT
# One program per figure or table of the paper, plus teaching examples: a CMake project of its own that uses polygrain
# the way a user's project does, so that every example is also a consumer test and a template to copy.
#   standalone: cmake -S examples -B build/ex -DCMAKE_PREFIX_PATH=<where polygrain is installed>
#   in polygrain's own build (POLYGRAIN_BUILD_EXAMPLES, on by default there): add_subdirectory(examples)
# Nothing here may refer to polygrain's source or build tree: the library comes from polygrain::polygrain alone, and
# the only include folder added is this one (for common/*.hpp, the examples' shared helpers).
cmake_minimum_required(VERSION 3.21...3.25) # 3.21: PROJECT_IS_TOP_LEVEL
project(polygrain_examples LANGUAGES CXX)

# Inside polygrain's build the target already exists (and an installed copy must not shadow the tree being built).
if(NOT TARGET polygrain::polygrain)
  find_package(polygrain 0.1 CONFIG REQUIRED OPTIONAL_COMPONENTS mpi)
endif()

# The figure examples run minutes to hours: an unoptimised build by accident would be far slower still.
get_property(_polygrain_examples_multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
if(PROJECT_IS_TOP_LEVEL AND NOT _polygrain_examples_multi_config AND NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (the examples default to Release)" FORCE)
endif()

# Within polygrain's build the examples get polygrain's own warning flags (cmake/polygrainWarnings.cmake); on their
# own, the usual strict set. -Wmaybe-uninitialized is off for g++ in both: at -O2 it fires inside Boost.Geometry and
# Eigen, inlined from polygrain's overlap code (a false positive), even though the installed headers are SYSTEM.
function(polygrain_examples_set_warnings target)
  if(COMMAND polygrain_set_warnings)
    polygrain_set_warnings(${target} BOOST_OVERLAY)
  elseif(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
    endif()
  elseif(MSVC)
    target_compile_options(${target} PRIVATE /W4)
  endif()
endfunction()

if(PROJECT_IS_TOP_LEVEL)
  enable_testing()
endif()

# -march=native for this machine's CPU (off by default: the binaries must run on any x86-64; docs/performance.md
# measures what it buys). Inside polygrain's build the top-level option of the same name is used.
option(POLYGRAIN_NATIVE "Compile the examples for this machine's CPU (-march=native)" OFF)

# Each examples/<name>.cpp becomes the executable <name>, and a ctest smoke test runs it at smoke fidelity (the tiny
# preset: every code path in seconds; the geometry examples treat it as quick) into this build tree.
file(GLOB polygrain_examples CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src IN LISTS polygrain_examples)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE polygrain::polygrain)
  polygrain_examples_set_warnings(${name})
  if(POLYGRAIN_NATIVE AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${name} PRIVATE -march=native)
  endif()
  add_test(NAME example.${name}
           COMMAND ${name} --fidelity smoke --out ${CMAKE_CURRENT_BINARY_DIR}/example-out/${name})
endforeach()

# tradeoffs reuses the runs cached in its output folder; its smoke test starts from an empty one, so that a second
# ctest run measures again instead of only re-reading.
add_test(NAME example.tradeoffs_clean
         COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_CURRENT_BINARY_DIR}/example-out/tradeoffs)
set_tests_properties(example.tradeoffs_clean PROPERTIES FIXTURES_SETUP tradeoffs_out)
set_tests_properties(example.tradeoffs PROPERTIES FIXTURES_REQUIRED tradeoffs_out)
# The full study (20×20) leaves the knobs measured elsewhere out, and says so instead of running nothing.
add_test(NAME example.tradeoffs_full_refuses_knob
         COMMAND tradeoffs --fidelity full --knobs dt,integrator --out ${CMAKE_CURRENT_BINARY_DIR}/example-out/tradeoffs-refused)
set_tests_properties(example.tradeoffs_full_refuses_knob PROPERTIES
  PASS_REGULAR_EXPRESSION "the knob 'integrator' is not part of the full study")
# size_study caches its runs the same way: its smoke test starts from an empty folder, and a second test reruns it
# there, requiring every run read back from the cache, the same table byte for byte, and the figure drawn
# (tests/examples/check_size_study.sh, beside this folder in polygrain's repository).
add_test(NAME example.size_study_clean
         COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_CURRENT_BINARY_DIR}/example-out/size_study)
set_tests_properties(example.size_study_clean PROPERTIES FIXTURES_SETUP size_study_out)
set_tests_properties(example.size_study PROPERTIES FIXTURES_REQUIRED size_study_out FIXTURES_SETUP size_study_run)

# campaign_runner runs the state grid under mpiexec too when polygrain::mpi is there (docs/cluster.md).
if(TARGET polygrain::mpi)
  target_link_libraries(campaign_runner PRIVATE polygrain::mpi)
  target_compile_definitions(campaign_runner PRIVATE POLYGRAIN_CAMPAIGN_RUNNER_MPI=1)
endif()

# The campaign executors as processes (threads, slices, SIGTERM and resume, rejected files; MPI ranks), against the
# 1-thread store byte for byte: tests/campaign/check_executors.sh, beside this folder in polygrain's repository.
get_filename_component(_polygrain_repository_root ${CMAKE_CURRENT_SOURCE_DIR} DIRECTORY)
set(_polygrain_check_executors ${_polygrain_repository_root}/tests/campaign/check_executors.sh)
find_program(POLYGRAIN_EXAMPLES_BASH bash)
if(EXISTS ${_polygrain_check_executors} AND POLYGRAIN_EXAMPLES_BASH)
  add_test(NAME campaign.executors
           COMMAND ${POLYGRAIN_EXAMPLES_BASH} ${_polygrain_check_executors} threads $<TARGET_FILE:campaign_runner>
                   ${CMAKE_CURRENT_BINARY_DIR}/campaign-executors)
  set_tests_properties(campaign.executors PROPERTIES TIMEOUT 600)
  if(TARGET polygrain::mpi AND MPIEXEC_EXECUTABLE)
    add_test(NAME campaign.mpi
             COMMAND ${POLYGRAIN_EXAMPLES_BASH} ${_polygrain_check_executors} mpi $<TARGET_FILE:campaign_runner>
                     ${CMAKE_CURRENT_BINARY_DIR}/campaign-mpi ${MPIEXEC_EXECUTABLE})
    set_tests_properties(campaign.mpi PROPERTIES TIMEOUT 600)
  else()
    message(STATUS "polygrain examples: MPI not found: the test campaign.mpi is skipped")
  endif()
endif()

# The size study resumed from its cache (see example.size_study_clean above).
set(_polygrain_check_size_study ${_polygrain_repository_root}/tests/examples/check_size_study.sh)
if(EXISTS ${_polygrain_check_size_study} AND POLYGRAIN_EXAMPLES_BASH)
  add_test(NAME example.size_study_resumes
           COMMAND ${POLYGRAIN_EXAMPLES_BASH} ${_polygrain_check_size_study} $<TARGET_FILE:size_study>
                   ${CMAKE_CURRENT_BINARY_DIR}/example-out/size_study ${CMAKE_CURRENT_SOURCE_DIR}/figures/size_study.gp)
  set_tests_properties(example.size_study_resumes PROPERTIES FIXTURES_REQUIRED size_study_run TIMEOUT 300)
endif()

# --lattice N (the laboratory examples): the preset's sample with another side, run and written into summary.json; a
# side the tessellation cannot have, and --lattice given to an example whose sample is not the preset's, are refused
# with the option named.
if(POLYGRAIN_EXAMPLES_BASH)
  add_test(NAME example.cli_lattice
           COMMAND ${POLYGRAIN_EXAMPLES_BASH} -c
                   "out=$(\"$0\" --fidelity smoke --lattice 4 --out \"$1\" 2>&1) && grep -q '(smoke, 4x4,' <<<\"$out\" && grep -q '\"lattice\":4' \"$1/summary.json\""
                   $<TARGET_FILE:biaxial_calibration> ${CMAKE_CURRENT_BINARY_DIR}/example-out/cli-lattice)
endif()
add_test(NAME example.cli_lattice_refused_side
         COMMAND biaxial_calibration --fidelity smoke --lattice 2 --out ${CMAKE_CURRENT_BINARY_DIR}/example-out/cli-lattice)
set_tests_properties(example.cli_lattice_refused_side PROPERTIES
  PASS_REGULAR_EXPRESSION "--lattice expects a side of 3 to 400 polygons, got 2")
add_test(NAME example.cli_lattice_refused_elsewhere
         COMMAND fig01_voronoi --fidelity smoke --lattice 8 --out ${CMAKE_CURRENT_BINARY_DIR}/example-out/cli-lattice)
set_tests_properties(example.cli_lattice_refused_elsewhere PROPERTIES
  PASS_REGULAR_EXPRESSION "--lattice is not an option of this example")

# The reproduction runner on the tiny preset: every figure example at smoke fidelity through scripts/reproduce.sh
# (gnuplot included) and scripts/report.sh, which fails if an example fails, draws no figure or writes no
# summary.json. The smoke grid has too few states for some fits, so their NaN is allowed here (and counted in the
# report); at quick and paper fidelity a non-finite compared number fails the run. Not a timing test. The runner
# sits beside this folder in polygrain's repository; a copy of examples/ without it just has no such test.
get_filename_component(_polygrain_repository ${CMAKE_CURRENT_SOURCE_DIR} DIRECTORY)
set(_polygrain_reproduce ${_polygrain_repository}/scripts/reproduce.sh)
find_program(POLYGRAIN_BASH bash)
find_program(POLYGRAIN_GNUPLOT gnuplot)
if(EXISTS ${_polygrain_reproduce} AND POLYGRAIN_BASH AND POLYGRAIN_GNUPLOT)
  add_test(NAME reproduction.smoke
           COMMAND ${POLYGRAIN_BASH} ${_polygrain_reproduce}
                   --examples-dir ${CMAKE_CURRENT_BINARY_DIR} --out-root ${CMAKE_CURRENT_BINARY_DIR}/reproduction-smoke
                   --fidelity smoke --threads 2
           WORKING_DIRECTORY ${_polygrain_repository})
  set_tests_properties(reproduction.smoke PROPERTIES ENVIRONMENT "POLYGRAIN_SKIP_SETUP=1;POLYGRAIN_REPORT_ALLOW_NONFINITE=1" TIMEOUT 900)
  # The ensemble path: --seeds 2 runs both seeds into reproduction-ensemble/seeds/, merges them (scripts/ensemble.sh)
  # and reports the merge (~25 s); it fails if an example, the merge or a report fails.
  add_test(NAME reproduction.smoke_ensemble
           COMMAND ${POLYGRAIN_BASH} ${_polygrain_reproduce}
                   --examples-dir ${CMAKE_CURRENT_BINARY_DIR} --out-root ${CMAKE_CURRENT_BINARY_DIR}/reproduction-ensemble
                   --fidelity smoke --threads 2 --seeds 2
           WORKING_DIRECTORY ${_polygrain_repository})
  set_tests_properties(reproduction.smoke_ensemble PROPERTIES
    ENVIRONMENT "POLYGRAIN_SKIP_SETUP=1;POLYGRAIN_REPORT_ALLOW_NONFINITE=1" TIMEOUT 900)
  # The loading-time ladder's runner (scripts/alpha4_ladder.sh) at smoke fidelity on two states: rate_check per q/p,
  # the figure and the table; it fails if a run, gnuplot or the table fails. The runner keeps finished states, so a
  # fixture empties its folder first (else a second ctest run would only redraw).
  add_test(NAME scripts.alpha4_ladder_clean
           COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_CURRENT_BINARY_DIR}/alpha4-ladder)
  set_tests_properties(scripts.alpha4_ladder_clean PROPERTIES FIXTURES_SETUP alpha4_ladder_root)
  add_test(NAME scripts.alpha4_ladder
           COMMAND ${POLYGRAIN_BASH} ${_polygrain_repository}/scripts/alpha4_ladder.sh
                   --fidelity smoke --qp "0 0.4" --alpha4 10,20 --directions 6 --jobs 2
                   --exe $<TARGET_FILE:rate_check> --root ${CMAKE_CURRENT_BINARY_DIR}/alpha4-ladder
           WORKING_DIRECTORY ${_polygrain_repository})
  set_tests_properties(scripts.alpha4_ladder PROPERTIES TIMEOUT 300 FIXTURES_REQUIRED alpha4_ladder_root
    PASS_REGULAR_EXPRESSION "wrote .*alpha4_ladder.png and .*alpha4_ladder.md")
endif()
