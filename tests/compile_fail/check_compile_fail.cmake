# One compile-fail case, run by ctest as `cmake -DBUILD_DIR=... -DTARGET=... -DEXPECTED=... [-DCONFIG=...] -P`.
# Builds TARGET and passes only if
#   * the build fails,
#   * exactly one compiler diagnostic is an error (a line with "error:" or MSVC's "error Cnnnn:"), and
#   * that error contains EXPECTED, a literal prefix of the static_assert message.
# So a case fails for exactly the reason it claims: a second violated requirement (a second ContactLaw message),
# or any other error (a typo in the case, a missing include), fails the test, where a regular expression that
# only looks for the message somewhere in the output would still pass.
foreach(var BUILD_DIR TARGET EXPECTED)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "check_compile_fail.cmake: -D${var}=... is required")
  endif()
endforeach()
set(config_args)
if(CONFIG)
  set(config_args --config ${CONFIG})
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${BUILD_DIR} --target ${TARGET} ${config_args}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
# Semicolons would split the lines below into list elements: they carry no information here.
string(REPLACE ";" "," out "${out}")
string(REPLACE ";" "," EXPECTED "${EXPECTED}")
string(REGEX MATCHALL "[^\n]*error( C[0-9]+)?:[^\n]*" errors "${out}")
list(LENGTH errors n_errors)
set(why "")
if(rc EQUAL 0)
  set(why "the case compiled (exit code 0), expected it to fail")
elseif(NOT n_errors EQUAL 1)
  set(why "expected exactly one error, got ${n_errors}")
else()
  string(FIND "${errors}" "${EXPECTED}" at)
  if(at LESS 0)
    set(why "the one error is not the expected one")
  endif()
endif()
if(why)
  message("${out}")
  message(FATAL_ERROR "compile_fail ${TARGET}: ${why}\n  expected: ${EXPECTED}\n  errors:\n    ${errors}")
endif()
message(STATUS "compile_fail ${TARGET}: fails with exactly the expected error: ${errors}")
