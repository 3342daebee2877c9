# The Boost.Geometry oracle tests get their own executable. They compile Boost.Geometry with
# BOOST_GEOMETRY_NO_ROBUSTNESS (boost_geometry_overlap.hpp requires it: Boost 1.74's default rescaling is only
# ~2e-5 accurate), and that macro changes the bodies of Boost's inline templates (sectionalize's box
# enlargement, the turn handlers of get_turn_info). Linked into polygrain_tests, whose other translation units
# use Boost.Geometry without it (is_valid, within ...), the linker would keep one of two different definitions
# of the same symbols: an ODR violation that can silently change the other tests' results.
# The sources here are deliberately not named *_test.cpp, so the unit-test glob of tests/CMakeLists.txt does
# not pick them up; tests/CMakeLists.txt adds this folder with add_subdirectory(unit/geometry/oracle).

set(polygrain_tests_dir ${CMAKE_CURRENT_SOURCE_DIR}/../../..)
add_executable(polygrain_oracle_tests convex_overlap_differential.cpp)
target_include_directories(polygrain_oracle_tests PRIVATE ${polygrain_tests_dir}) # catch.hpp, support/
# For the whole executable, so that a second source file added here cannot disagree with the first.
target_compile_definitions(polygrain_oracle_tests PRIVATE BOOST_GEOMETRY_NO_ROBUSTNESS)
target_link_libraries(polygrain_oracle_tests PRIVATE polygrain::polygrain Catch2::Catch2WithMain)
polygrain_set_warnings(polygrain_oracle_tests BOOST_OVERLAY)
# Boost 1.74's own area.hpp pulls in a deprecated Boost header, which prints a #pragma message per TU.
target_compile_definitions(polygrain_oracle_tests PRIVATE BOOST_ALLOW_DEPRECATED_HEADERS)
catch_discover_tests(polygrain_oracle_tests)
