# Compile-fail tests of the ContactLaw contract (style.md §B.12). Each broken law is a tiny translation unit in
# an EXCLUDE_FROM_ALL object library; its ctest builds that target and passes only if the build output shows
# the expected static_assert message. PASS_REGULAR_EXPRESSION alone decides (CMake then ignores the exit code;
# WILL_FAIL would invert the result). A valid law built the same way is the control.
# Enabled from tests/CMakeLists.txt with add_subdirectory(compile_fail).

set(polygrain_compile_fail_cases
  no_history_type                "ContactLaw: needs nested types scalar_type and history_type"
  wrong_call_signature           "ContactLaw: needs a const call law\\(contact_geometry<S> const&"
  non_trivially_copyable_history "ContactLaw: history_type must be trivially copyable")

function(polygrain_build_test name)
  add_library(compile_fail_${name} OBJECT EXCLUDE_FROM_ALL ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  target_link_libraries(compile_fail_${name} PRIVATE polygrain::polygrain)
  add_test(NAME compile_fail.${name}
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target compile_fail_${name} --config $<CONFIG>)
  # One build at a time: concurrent `cmake --build` runs on one tree can race on its bookkeeping.
  set_tests_properties(compile_fail.${name} PROPERTIES LABELS compile_fail RESOURCE_LOCK polygrain_build_tree)
endfunction()

list(LENGTH polygrain_compile_fail_cases n)
math(EXPR last "${n} - 1")
foreach(i RANGE 0 ${last} 2)
  math(EXPR j "${i} + 1")
  list(GET polygrain_compile_fail_cases ${i} name)
  list(GET polygrain_compile_fail_cases ${j} message)
  polygrain_build_test(${name})
  set_tests_properties(compile_fail.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${message}")
endforeach()

polygrain_build_test(models_contact_law) # the control: passes on a successful build (exit code 0)
