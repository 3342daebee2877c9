cmake_minimum_required(VERSION 3.21...3.25) # 3.21: PROJECT_IS_TOP_LEVEL
# The version comes from the checked-in include/polygrain/version.hpp, its single source of truth.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/include/polygrain/version.hpp _polygrain_version_lines
     REGEX "^#define POLYGRAIN_VERSION_(MAJOR|MINOR|PATCH) +[0-9]+$")
foreach(_part IN ITEMS MAJOR MINOR PATCH)
  string(REGEX MATCH "POLYGRAIN_VERSION_${_part} +([0-9]+)" _match "${_polygrain_version_lines}")
  if(NOT _match)
    message(FATAL_ERROR "include/polygrain/version.hpp defines no POLYGRAIN_VERSION_${_part} <number>")
  endif()
  set(_polygrain_version_${_part} ${CMAKE_MATCH_1})
endforeach()
project(polygrain VERSION ${_polygrain_version_MAJOR}.${_polygrain_version_MINOR}.${_polygrain_version_PATCH}
        DESCRIPTION "2D discrete-element simulation of convex polygons and the micro-mechanics of their anisotropy"
        LANGUAGES CXX)
if(POLICY CMP0167) # CMake >= 3.30: use BoostConfig, not FindBoost
  cmake_policy(SET CMP0167 NEW)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Tests, examples and benchmarks exist only for polygrain's own developers: a project that pulls polygrain in
# with add_subdirectory or FetchContent gets the library target and nothing else.
option(POLYGRAIN_BUILD_TESTS "Build polygrain's tests" ${PROJECT_IS_TOP_LEVEL})
option(POLYGRAIN_BUILD_EXAMPLES "Build polygrain's examples (one per figure of the paper)" ${PROJECT_IS_TOP_LEVEL})
option(POLYGRAIN_BUILD_BENCHMARKS "Build polygrain's benchmarks (tests/bench: timing loops that print ratios)" OFF)
option(POLYGRAIN_INSTALL "Generate polygrain's install rules" ${PROJECT_IS_TOP_LEVEL})
# Native code (-march=native) for the examples and benchmarks only, never on the exported target: a package must
# run on any x86-64. What it buys is measured in docs/performance.md.
option(POLYGRAIN_NATIVE "Compile polygrain's examples and benchmarks for this machine's CPU (-march=native)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE) # Eigen3::Eigen
find_package(Boost 1.74 REQUIRED)           # Boost::headers (Geometry is header-only)
find_package(Threads REQUIRED)              # Threads::Threads (the probes' thread pool)

add_library(polygrain INTERFACE)
add_library(polygrain::polygrain ALIAS polygrain)
target_include_directories(polygrain INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(polygrain INTERFACE cxx_std_17) # never warning flags on the exported target
target_link_libraries(polygrain INTERFACE Eigen3::Eigen Boost::headers Threads::Threads)

# The optional component polygrain::mpi: the MPI executor of campaigns (include/polygrain/mpi/), for users who link
# find_package(polygrain COMPONENTS mpi). The core library never needs MPI; without it everything else builds.
option(POLYGRAIN_WITH_MPI "Provide the component polygrain::mpi when MPI is found" ON)
if(POLYGRAIN_WITH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
endif()
if(MPI_CXX_FOUND)
  add_library(polygrain_mpi INTERFACE)
  add_library(polygrain::mpi ALIAS polygrain_mpi)
  set_target_properties(polygrain_mpi PROPERTIES EXPORT_NAME mpi)
  target_link_libraries(polygrain_mpi INTERFACE polygrain MPI::MPI_CXX)
  message(STATUS "polygrain: MPI found (MPI ${MPI_CXX_VERSION}): the component polygrain::mpi and its tests are built")
else()
  message(STATUS "polygrain: MPI not found: the component polygrain::mpi is not built and the MPI tests are skipped "
                 "(Debian: apt-get install libopenmpi-dev openmpi-bin)")
endif()

if(POLYGRAIN_BUILD_TESTS OR POLYGRAIN_BUILD_EXAMPLES OR POLYGRAIN_BUILD_BENCHMARKS)
  include(${PROJECT_SOURCE_DIR}/cmake/polygrainWarnings.cmake)
endif()

if(POLYGRAIN_BUILD_TESTS)
  include(CTest)
  if(BUILD_TESTING)
    add_subdirectory(tests)
  endif()
endif()
if(POLYGRAIN_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(POLYGRAIN_BUILD_BENCHMARKS)
  add_subdirectory(tests/bench)
endif()

if(POLYGRAIN_INSTALL)
  set(POLYGRAIN_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/polygrain) # header-only: arch-independent share/
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(TARGETS polygrain EXPORT polygrainTargets)
  install(EXPORT polygrainTargets NAMESPACE polygrain:: DESTINATION ${POLYGRAIN_CMAKE_DIR})
  if(TARGET polygrain_mpi)
    install(TARGETS polygrain_mpi EXPORT polygrainMpiTargets)
    install(EXPORT polygrainMpiTargets NAMESPACE polygrain:: DESTINATION ${POLYGRAIN_CMAKE_DIR})
  endif()
  configure_package_config_file(cmake/polygrainConfig.cmake.in ${PROJECT_BINARY_DIR}/polygrainConfig.cmake
                                INSTALL_DESTINATION ${POLYGRAIN_CMAKE_DIR})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/polygrainConfigVersion.cmake
                                   COMPATIBILITY SameMinorVersion # 0.x: a minor release may break the API
                                   ARCH_INDEPENDENT)
  install(FILES ${PROJECT_BINARY_DIR}/polygrainConfig.cmake ${PROJECT_BINARY_DIR}/polygrainConfigVersion.cmake
          DESTINATION ${POLYGRAIN_CMAKE_DIR})
  install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/polygrain)
endif()
