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

# The C++ blocks of README.md and docs/ (doc_snippets.cmake says how a block is marked):
#   docs.snippets_marked       every block says how it is compiled (a block without a marker fails);
#   docs.snippets_catch_bad    the fixture tree with an unmarked block, an unknown harness and a drifted quote
#                              must fail, reporting each;
#   docs.snippet.<doc>_<k>     block k of <doc>, alone or in its harness (tests/docs/harness/), compiled with
#                              the tests' warnings and run; its exit code decides. A compile error is a build
#                              error that names the Markdown file and line (#line directives).
add_test(NAME docs.snippets_marked
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_snippets.cmake)
add_test(NAME docs.snippets_catch_bad
         COMMAND ${CMAKE_COMMAND} -DROOT=${_fixtures}/snippets_bad -P ${CMAKE_CURRENT_SOURCE_DIR}/check_doc_snippets.cmake)
set_tests_properties(docs.snippets_catch_bad PROPERTIES PASS_REGULAR_EXPRESSION
  "README.md:4: a C\\+\\+ block without a marker.*docs/guide.md:8: no harness tests/docs/harness/nowhere.cpp.*docs/guide.md:24: the block is not a verbatim excerpt of src/demo.cpp.*6 blocks: 1 programs, 1 fragments, 2 quoted, 1 illustrations, 1 unmarked; 3 errors")
set_tests_properties(docs.snippets_marked docs.snippets_catch_bad PROPERTIES LABELS docs)

include(${CMAKE_CURRENT_SOURCE_DIR}/doc_snippets.cmake)
polygrain_scan_doc_snippets(${PROJECT_SOURCE_DIR})
file(GLOB _doc_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/docs/*.md
     ${PROJECT_SOURCE_DIR}/docs/*/*.md ${CMAKE_CURRENT_SOURCE_DIR}/harness/*.cpp)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_doc_sources}) # an edited doc re-extracts
foreach(_id IN LISTS POLYGRAIN_DOC_SNIPPETS)
  set(_source ${CMAKE_CURRENT_BINARY_DIR}/snippets/${_id}.cpp)
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/snippets)
  polygrain_doc_snippet_source(${_id} ${_source})
  add_executable(doc_snippet_${_id} ${_source})
  target_include_directories(doc_snippet_${_id} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(doc_snippet_${_id} PRIVATE polygrain::polygrain)
  file(READ ${_source} _text)
  if(_text MATCHES "#include \"catch.hpp\"")
    target_link_libraries(doc_snippet_${_id} PRIVATE Catch2::Catch2WithMain)
  endif()
  polygrain_set_warnings(doc_snippet_${_id})
  add_test(NAME docs.snippet.${_id} COMMAND doc_snippet_${_id})
  set_tests_properties(docs.snippet.${_id} PROPERTIES LABELS docs)
endforeach()
