# SPDX-License-Identifier: MIT
# The code blocks of README.md and docs/**/*.md, found and classified for compilation. Included by
# tests/docs/CMakeLists.txt (which builds and runs each block as a test) and by check_doc_snippets.cmake
# (the test that every block is marked).
#
# Every ```cpp (or ```c++) block must follow, on the line just above its fence, one marker:
#   <!-- snippet: <path> -->                 quoted from a file that a test compiles (an example, a test): must
#                                            be a verbatim excerpt of it (its lines, consecutive, indentation
#                                            aside); not built again here
#   <!-- doc-test: program -->               a whole program: compiled, linked and run; exit code 0 passes
#   <!-- doc-test: <harness> -->             a fragment: pasted into tests/docs/harness/<harness>.cpp at its line
#                                            `// [snippet]` (the harness supplies the includes and the objects
#                                            the fragment names), then compiled, linked and run
#   <!-- doc-test: illustration: <why> -->   not code of a program (a signature list, a pattern with "..."): not
#                                            compiled; the reason is required, and the count is reported
# A block without a marker, an unknown harness or a harness without `// [snippet]` is an error.
#
# Works on whole strings (string(FIND)/SUBSTRING), never on CMake lists of code lines, so `;` is harmless.

# polygrain_scan_doc_snippets(<root>) sets in the caller's scope:
#   POLYGRAIN_DOC_SNIPPETS       ids of the blocks to build, "<doc path with / and . as _>_<k>" (k from 1)
#   POLYGRAIN_DOC_SNIPPET_<id>_DOC, _LINE (the fence's line), _HARNESS (empty for a program), _CODE
#   POLYGRAIN_DOC_SNIPPET_ERRORS  one message per problem
#   POLYGRAIN_DOC_SNIPPET_COUNTS  "N blocks: P programs, F fragments, Q quoted, I illustrations, U unmarked"
macro(polygrain_scan_doc_snippets root)
  set(POLYGRAIN_DOC_SNIPPETS)
  set(POLYGRAIN_DOC_SNIPPET_ERRORS)
  set(_pds_programs 0)
  set(_pds_fragments 0)
  set(_pds_quoted 0)
  set(_pds_illustrations 0)
  set(_pds_unmarked 0)
  file(GLOB_RECURSE _pds_docs RELATIVE "${root}" "${root}/docs/*.md")
  list(SORT _pds_docs)
  list(PREPEND _pds_docs README.md)
  foreach(_pds_doc IN LISTS _pds_docs)
    file(READ "${root}/${_pds_doc}" _pds_text)
    string(MAKE_C_IDENTIFIER "${_pds_doc}" _pds_stem)
    set(_pds_k 0)
    set(_pds_offset 0)  # characters of _pds_text before _pds_rest
    set(_pds_rest "${_pds_text}")
    while(TRUE)
      # The next fence of a C++ block at the start of a line.
      string(REGEX MATCH "(^|\n)```(cpp|c\\+\\+)[ \t]*\n" _pds_fence "${_pds_rest}")
      if(NOT _pds_fence)
        break()
      endif()
      string(FIND "${_pds_rest}" "${_pds_fence}" _pds_at)
      string(SUBSTRING "${_pds_rest}" 0 ${_pds_at} _pds_before)
      string(LENGTH "${_pds_fence}" _pds_fence_length)
      math(EXPR _pds_code_at "${_pds_at} + ${_pds_fence_length}")
      string(SUBSTRING "${_pds_rest}" ${_pds_code_at} -1 _pds_after)
      string(FIND "${_pds_after}" "\n```" _pds_end)
      if(_pds_end EQUAL -1)
        list(APPEND POLYGRAIN_DOC_SNIPPET_ERRORS "${_pds_doc}: a ```cpp block is never closed")
        break()
      endif()
      math(EXPR _pds_end "${_pds_end} + 1")
      string(SUBSTRING "${_pds_after}" 0 ${_pds_end} _pds_code)
      # The line number of the fence: newlines before it, plus one (plus one more if the match began with "\n").
      math(EXPR _pds_abs "${_pds_offset} + ${_pds_at}")
      string(SUBSTRING "${_pds_text}" 0 ${_pds_abs} _pds_head)
      string(REGEX MATCHALL "\n" _pds_newlines "${_pds_head}")
      list(LENGTH _pds_newlines _pds_line)
      if(_pds_fence MATCHES "^\n")
        math(EXPR _pds_line "${_pds_line} + 2")
      else()
        math(EXPR _pds_line "${_pds_line} + 1")
      endif()
      # The marker: the last line before the fence.
      string(FIND "${_pds_head}" "\n" _pds_last_eol REVERSE)
      if(_pds_fence MATCHES "^\n")
        math(EXPR _pds_from "${_pds_last_eol} + 1")
        string(SUBSTRING "${_pds_head}" ${_pds_from} -1 _pds_marker)
      else()
        set(_pds_marker "")
      endif()
      math(EXPR _pds_k "${_pds_k} + 1")
      set(_pds_where "${_pds_doc}:${_pds_line}")
      if(_pds_marker MATCHES "^<!-- snippet: ([^ ]+) -->")
        math(EXPR _pds_quoted "${_pds_quoted} + 1")
        # A quote must be a verbatim excerpt of the compiled file: its lines, consecutive, indentation aside.
        set(_pds_quoted_path "${CMAKE_MATCH_1}")
        set(_pds_quoted_file "${root}/${_pds_quoted_path}")
        if(NOT EXISTS "${_pds_quoted_file}")
          list(APPEND POLYGRAIN_DOC_SNIPPET_ERRORS "${_pds_where}: quotes ${_pds_quoted_path}, which does not exist")
        else()
          file(READ "${_pds_quoted_file}" _pds_source)
          string(REGEX REPLACE "\n[ \t]+" "\n" _pds_source "\n${_pds_source}\n")
          string(REGEX REPLACE "\n[ \t]+" "\n" _pds_excerpt "\n${_pds_code}")
          string(FIND "${_pds_source}" "${_pds_excerpt}" _pds_found)
          if(_pds_found EQUAL -1)
            list(APPEND POLYGRAIN_DOC_SNIPPET_ERRORS
                 "${_pds_where}: the block is not a verbatim excerpt of ${_pds_quoted_path} (its lines, consecutive, indentation aside)")
          endif()
        endif()
      elseif(_pds_marker MATCHES "^<!-- doc-test: illustration: [^ ].* -->")
        math(EXPR _pds_illustrations "${_pds_illustrations} + 1")
      elseif(_pds_marker MATCHES "^<!-- doc-test: ([a-z0-9_]+) -->")
        set(_pds_mode "${CMAKE_MATCH_1}")
        set(_pds_id "${_pds_stem}_${_pds_k}")
        set(_pds_ok TRUE)
        if(_pds_mode STREQUAL "program")
          set(_pds_harness "")
          math(EXPR _pds_programs "${_pds_programs} + 1")
        else()
          set(_pds_harness "${root}/tests/docs/harness/${_pds_mode}.cpp")
          if(NOT EXISTS "${_pds_harness}")
            list(APPEND POLYGRAIN_DOC_SNIPPET_ERRORS "${_pds_where}: no harness tests/docs/harness/${_pds_mode}.cpp")
            set(_pds_ok FALSE)
          else()
            file(READ "${_pds_harness}" _pds_harness_text)
            string(FIND "${_pds_harness_text}" "// [snippet]\n" _pds_slot)
            if(_pds_slot EQUAL -1)
              list(APPEND POLYGRAIN_DOC_SNIPPET_ERRORS
                   "${_pds_where}: tests/docs/harness/${_pds_mode}.cpp has no line `// [snippet]`")
              set(_pds_ok FALSE)
            endif()
          endif()
          math(EXPR _pds_fragments "${_pds_fragments} + 1")
        endif()
        if(_pds_ok)
          list(APPEND POLYGRAIN_DOC_SNIPPETS "${_pds_id}")
          set(POLYGRAIN_DOC_SNIPPET_${_pds_id}_DOC "${_pds_doc}")
          set(POLYGRAIN_DOC_SNIPPET_${_pds_id}_LINE "${_pds_line}")
          set(POLYGRAIN_DOC_SNIPPET_${_pds_id}_HARNESS "${_pds_harness}")
          set(POLYGRAIN_DOC_SNIPPET_${_pds_id}_CODE "${_pds_code}")
        endif()
      else()
        math(EXPR _pds_unmarked "${_pds_unmarked} + 1")
        list(APPEND POLYGRAIN_DOC_SNIPPET_ERRORS
             "${_pds_where}: a C++ block without a marker on the line above its fence (doc-test: program, <harness> or illustration, or snippet: <file>: see tests/docs/doc_snippets.cmake)")
      endif()
      # Go on after the closing fence.
      math(EXPR _pds_skip "${_pds_code_at} + ${_pds_end} + 3")
      string(SUBSTRING "${_pds_rest}" ${_pds_skip} -1 _pds_rest)
      math(EXPR _pds_offset "${_pds_offset} + ${_pds_skip}")
    endwhile()
  endforeach()
  list(LENGTH POLYGRAIN_DOC_SNIPPETS _pds_built)
  math(EXPR _pds_total "${_pds_programs} + ${_pds_fragments} + ${_pds_quoted} + ${_pds_illustrations} + ${_pds_unmarked}")
  set(POLYGRAIN_DOC_SNIPPET_COUNTS
      "${_pds_total} blocks: ${_pds_programs} programs, ${_pds_fragments} fragments, ${_pds_quoted} quoted, ${_pds_illustrations} illustrations, ${_pds_unmarked} unmarked")
endmacro()

# polygrain_doc_snippet_source(<id> <out file>): writes the translation unit of block <id> (only if it changed, so
# that a reconfigure does not rebuild it): the harness with the block at `// [snippet]`, or the block alone, with
# #line directives so that a compiler error names the Markdown file and line.
function(polygrain_doc_snippet_source id out)
  set(_doc "${POLYGRAIN_DOC_SNIPPET_${id}_DOC}")
  math(EXPR _first "${POLYGRAIN_DOC_SNIPPET_${id}_LINE} + 1")
  set(_code "#line ${_first} \"${_doc}\"\n${POLYGRAIN_DOC_SNIPPET_${id}_CODE}")
  set(_harness "${POLYGRAIN_DOC_SNIPPET_${id}_HARNESS}")
  if(_harness)
    file(READ "${_harness}" _text)
    string(FIND "${_text}" "// [snippet]\n" _slot)
    string(SUBSTRING "${_text}" 0 ${_slot} _head)
    math(EXPR _tail_at "${_slot} + 13")
    string(SUBSTRING "${_text}" ${_tail_at} -1 _tail)
    string(REGEX MATCHALL "\n" _lines "${_head}")
    list(LENGTH _lines _n)
    math(EXPR _resume "${_n} + 2")
    set(_code "${_head}${_code}#line ${_resume} \"${_harness}\"\n${_tail}")
  endif()
  file(WRITE "${out}.new" "${_code}")
  file(COPY_FILE "${out}.new" "${out}" ONLY_IF_DIFFERENT)
  file(REMOVE "${out}.new")
endfunction()
