# Compile-fail tests of the ContactLaw contract (style.md §B.12) and of engine::rates_of on a law without the
# optional rates() member. Each broken law is a tiny translation unit in an EXCLUDE_FROM_ALL object library that
# violates exactly one requirement; its ctest builds that target through check_compile_fail.cmake, which passes
# only if the build fails with exactly one error and that error carries the expected static_assert message (a
# literal prefix, below). One case per message of contact::check_contact_law<L>(); the call-signature message has
# two (a non-const call, a wrong return type); the rates_of message has two (a plain law, a composite_law one of
# whose parts lacks rates()).
# Valid laws built the same way are the controls: they must compile (exit code 0), among them a history taken by
# value or by const&, which the contract allows (docs/concepts/contact_law.md), and rates_of on laws that have
# rates() (law_with_rates).
# Enabled from tests/CMakeLists.txt with add_subdirectory(compile_fail).
set(polygrain_compile_fail_cases
  no_history_type                   "ContactLaw: needs nested types scalar_type and history_type"
  non_floating_point_scalar         "ContactLaw: scalar_type must be a floating-point type"
  non_trivially_copyable_history    "ContactLaw: history_type must be trivially copyable"
  non_default_constructible_history "ContactLaw: history_type must be default-constructible"
  wrong_call_signature              "ContactLaw: needs a const call law(contact_geometry<S> const&"
  wrong_return_type                 "ContactLaw: needs a const call law(contact_geometry<S> const&"
  rates_of_law_without_rates        "rates_of(law): the law has no member `contact_rates<S> rates() const`"
  rates_of_composite_part_without_rates "rates_of(law): the law has no member `contact_rates<S> rates() const`")

function(polygrain_compile_fail_target name)
  add_library(compile_fail_${name} OBJECT EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_link_libraries(compile_fail_${name} PRIVATE polygrain::polygrain)
endfunction()

list(LENGTH polygrain_compile_fail_cases n)
math(EXPR last "${n} - 1")
foreach(i RANGE 0 ${last} 2)
  math(EXPR j "${i} + 1")
  list(GET polygrain_compile_fail_cases ${i} name)
  list(GET polygrain_compile_fail_cases ${j} message)
  polygrain_compile_fail_target(${name})
  add_test(NAME compile_fail.${name}
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DTARGET=compile_fail_${name}
                   "-DEXPECTED=${message}" -DCONFIG=$<CONFIG> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_compile_fail.cmake)
  # One build at a time: concurrent `cmake --build` runs on one tree can race on its bookkeeping.
  set_tests_properties(compile_fail.${name} PROPERTIES LABELS compile_fail RESOURCE_LOCK polygrain_build_tree)
endforeach()

# The controls: pass on a successful build (exit code 0).
foreach(name models_contact_law history_by_value_or_const_ref law_with_rates)
  polygrain_compile_fail_target(${name})
  add_test(NAME compile_fail.${name}
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target compile_fail_${name} --config $<CONFIG>)
  set_tests_properties(compile_fail.${name} PROPERTIES LABELS compile_fail RESOURCE_LOCK polygrain_build_tree)
endforeach()
