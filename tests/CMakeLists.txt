# polygrain's test suite. Unit tests are discovered by file name (tests/unit/<module>/<header>_test.cpp), so
# a new test file needs no edit here. Everything runs under ctest; see scripts/test.sh.
find_package(Catch2 REQUIRED) # Debian 12: 2.13.10; Catch2 v3 elsewhere; both export Catch2::Catch2WithMain
include(Catch)

file(GLOB_RECURSE polygrain_unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp)
add_executable(polygrain_tests ${polygrain_unit_sources})
target_include_directories(polygrain_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(polygrain_tests PRIVATE polygrain::polygrain Catch2::Catch2WithMain)
polygrain_set_warnings(polygrain_tests)
# The determinism hashes are stored per scalar type: no FMA contraction may change results between builds.
target_compile_options(polygrain_tests PRIVATE -ffp-contract=off)
catch_discover_tests(polygrain_tests)

# The extremes suite (tests/extremes/<topic>_test.cpp): runs at the edge of stability, in float, at tiny and
# large pressures, far from the origin. Each case asserts the physical answer or the named error. Its own
# executable and the ctest label "extremes": `ctest -L extremes` runs just it (about a minute in all).
file(GLOB_RECURSE polygrain_extremes_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/extremes/*_test.cpp)
if(polygrain_extremes_sources)
  add_executable(polygrain_extremes ${polygrain_extremes_sources})
  target_include_directories(polygrain_extremes PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(polygrain_extremes PRIVATE polygrain::polygrain Catch2::Catch2WithMain)
  polygrain_set_warnings(polygrain_extremes)
  target_compile_options(polygrain_extremes PRIVATE -ffp-contract=off)
  catch_discover_tests(polygrain_extremes TEST_PREFIX "extremes." PROPERTIES LABELS extremes)
endif()

# The Boost.Geometry oracle needs BOOST_GEOMETRY_NO_ROBUSTNESS, which changes Boost's inline templates: it gets
# its own executable so that the macro cannot mix with other translation units (an ODR violation).
# The MPI executor stops the whole run when a task throws on a worker rank (component polygrain::mpi only).
if(TARGET polygrain::mpi AND MPIEXEC_EXECUTABLE)
  add_executable(polygrain_mpi_failure campaign/mpi_failure.cpp)
  target_link_libraries(polygrain_mpi_failure PRIVATE polygrain::mpi)
  polygrain_set_warnings(polygrain_mpi_failure)
  add_test(NAME campaign.mpi_failure
           COMMAND ${MPIEXEC_EXECUTABLE} -n 2 $<TARGET_FILE:polygrain_mpi_failure>
                   ${CMAKE_CURRENT_BINARY_DIR}/mpi-failure-store)
  set_tests_properties(campaign.mpi_failure PROPERTIES
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1"
    PASS_REGULAR_EXPRESSION "rank 1, prepare bad: the recorder of this test refuses 'bad'.*stopping every rank"
    TIMEOUT 120)
endif()

add_subdirectory(unit/geometry/oracle)

# Packaging: install into a stage folder, then build and run a consumer that finds it with find_package,
# and a second consumer that pulls polygrain in with add_subdirectory.
add_subdirectory(package)

# Contract violations must fail to compile with the documented static_assert message.
add_subdirectory(compile_fail)

# Every citation of docs/model.md must resolve, and the old internal notes must not be cited.
add_subdirectory(docs)
add_subdirectory(vtk)

# scripts/report.sh counts measured rows once per id and fails on inconsistent rows (fixture trees, no simulation).
find_program(POLYGRAIN_TEST_BASH bash)
if(POLYGRAIN_TEST_BASH)
  add_test(NAME reproduction.report_counting
           COMMAND ${POLYGRAIN_TEST_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/report/check_report_counting.sh)
  # scripts/ensemble.sh: an ensemble's verdict on the mean over the seeds, never on the best seed (fixture seeds).
  add_test(NAME reproduction.ensemble
           COMMAND ${POLYGRAIN_TEST_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/report/check_ensemble.sh)
endif()
