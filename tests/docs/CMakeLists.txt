# Documentation checks. Enabled from tests/CMakeLists.txt with add_subdirectory(docs).
#
# docs.model_references: every citation of docs/model.md in the tree (model.md §<n>, model.md erratum <k>) must
# name a heading or an errata row that exists, and no citation of the old internal notes may remain
# (check_model_references.cmake says exactly what it accepts and what it rejects).
# The fixtures prove that the checker can fail, and pin what it reports:
#   docs.model_references_catch_bad         a tree with missing sections and rows and stale forms: must fail;
#   docs.model_references_catch_bad_report  the same run reports each of them, in order, with the right counts;
#   docs.model_references_fixture_good      a tree with every accepted form: must pass, with the right count.
set(_check ${CMAKE_CURRENT_SOURCE_DIR}/check_model_references.cmake)
set(_fixtures ${CMAKE_CURRENT_SOURCE_DIR}/fixtures)

add_test(NAME docs.model_references COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${_check})

add_test(NAME docs.model_references_catch_bad COMMAND ${CMAKE_COMMAND} -DROOT=${_fixtures}/bad -P ${_check})
set_tests_properties(docs.model_references_catch_bad PROPERTIES WILL_FAIL TRUE)

# PASS_REGULAR_EXPRESSION alone decides here (CMake then ignores the exit code); the pattern requires every
# expected message in file order and the final counts (the summary may be wrapped, hence [ \n]+).
add_test(NAME docs.model_references_catch_bad_report COMMAND ${CMAKE_COMMAND} -DROOT=${_fixtures}/bad -P ${_check})
set_tests_properties(docs.model_references_catch_bad_report PROPERTIES PASS_REGULAR_EXPRESSION
  "demo.hpp:3: unresolved.*demo.hpp:4: unresolved.*demo.hpp:5: unresolved.*demo.hpp:7: unresolved.*demo.hpp:8: stale.*demo.hpp:9: stale.*demo.hpp:9: stale.*demo.hpp:9: stale.*demo.hpp:10: stale.*5 checked.*unresolved:[ \n]+4,[ \n]+stale:[ \n]+5")

add_test(NAME docs.model_references_fixture_good COMMAND ${CMAKE_COMMAND} -DROOT=${_fixtures}/good -P ${_check})
set_tests_properties(docs.model_references_fixture_good PROPERTIES PASS_REGULAR_EXPRESSION
  "37 checked \\(18 sections, 19 errata\\) in 6 files.*unresolved: 0, stale: 0")

set_tests_properties(docs.model_references docs.model_references_catch_bad docs.model_references_catch_bad_report
                     docs.model_references_fixture_good PROPERTIES LABELS docs)
