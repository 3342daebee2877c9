# polygrain_set_warnings(<target> [BOOST_OVERLAY])
# Strict warnings for polygrain's own tests, examples and benchmarks; never applied to the exported target.
# BOOST_OVERLAY: the translation unit runs Boost.Geometry overlay algorithms on Eigen points, which trigger
# -Wmaybe-uninitialized inside Boost at -O2 (Boost default-constructs Eigen boxes); silence just that one.
function(polygrain_set_warnings target)
  cmake_parse_arguments(arg "BOOST_OVERLAY" "" "" ${ARGN})
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
  if(arg_BOOST_OVERLAY)
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
endfunction()
