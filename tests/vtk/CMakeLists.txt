# SPDX-License-Identifier: MIT
# The VTK files read back by VTK itself. Enabled from tests/CMakeLists.txt with add_subdirectory(vtk); label "vtk".
#
#   vtk.write_files     polygrain_vtk_reference runs a box with servo walls and a sample under the stress contour
#                       and writes their snapshots (bodies, contacts, walls, contour, the three .vtk.series files)
#                       with reference.json, the counts and field values taken from the simulations;
#   vtk.read_with_vtk   read_vtk_files.py reads every one of them with VTK's vtkPolyDataReader (the reader ParaView
#                       uses for legacy .vtk files) and the .series files as JSON, and compares with the reference;
#   vtk.fill_box_run, vtk.fill_box_read (with the examples): examples/fill_box at smoke fidelity, and every
#                       .vtk.series of its output folder read the same way (no reference: structure and times).
#
# The reader is Debian's python3-vtk9 (scripts/test.sh installs it). It installs into the system interpreter
# /usr/bin/python3, which may not be the python3 first on PATH (pyenv, a virtualenv), so run_reader.cmake tries, when
# the test runs, POLYGRAIN_PYTHON (if set), the python3 on PATH at configure time and /usr/bin/python3, and uses the
# first that can import vtkmodules.vtkIOLegacy. If none can, the reading tests are still registered and FAIL, saying
# what is missing and how to install it: a build whose tests were meant to include this check must not pass without
# it. Configure with -DPOLYGRAIN_VTK_READER_TEST=OFF to leave the reading tests out (the writing test stays).
option(POLYGRAIN_VTK_READER_TEST "Read polygrain's VTK files back with VTK's Python reader (Debian: python3-vtk9)" ON)
set(POLYGRAIN_PYTHON "" CACHE FILEPATH "Python interpreter with VTK's Python modules for the vtk.* tests (empty: search)")

add_executable(polygrain_vtk_reference write_vtk_reference.cpp)
target_link_libraries(polygrain_vtk_reference PRIVATE polygrain::polygrain)
polygrain_set_warnings(polygrain_vtk_reference)

set(_vtk_files ${CMAKE_CURRENT_BINARY_DIR}/files)
add_test(NAME vtk.write_files COMMAND polygrain_vtk_reference ${_vtk_files})
set_tests_properties(vtk.write_files PROPERTIES FIXTURES_SETUP polygrain_vtk_files LABELS vtk)

if(POLYGRAIN_VTK_READER_TEST)
  set(_vtk_pythons ${POLYGRAIN_PYTHON})
  find_program(_vtk_path_python NAMES python3 NO_CACHE)
  if(_vtk_path_python)
    list(APPEND _vtk_pythons ${_vtk_path_python})
  endif()
  list(APPEND _vtk_pythons /usr/bin/python3)
  list(REMOVE_DUPLICATES _vtk_pythons)
  # A list in a -D argument: | instead of ; so that it survives as one argument.
  string(REPLACE ";" "|" _vtk_candidates "${_vtk_pythons}")
  set(_vtk_driver ${CMAKE_COMMAND} -DCANDIDATES=${_vtk_candidates}
                  -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/read_vtk_files.py -P ${CMAKE_CURRENT_SOURCE_DIR}/run_reader.cmake)

  add_test(NAME vtk.read_with_vtk COMMAND ${_vtk_driver} -- --reference ${_vtk_files}/walls ${_vtk_files}/contour)
  set_tests_properties(vtk.read_with_vtk PROPERTIES FIXTURES_REQUIRED polygrain_vtk_files LABELS vtk)

  if(POLYGRAIN_BUILD_EXAMPLES)
    # The example of docs/output.md, run into a folder of its own (example.fill_box writes elsewhere, in parallel).
    set(_vtk_fill_box ${CMAKE_CURRENT_BINARY_DIR}/fill_box)
    add_test(NAME vtk.fill_box_run COMMAND $<TARGET_FILE:fill_box> --fidelity smoke --out ${_vtk_fill_box})
    set_tests_properties(vtk.fill_box_run PROPERTIES FIXTURES_SETUP polygrain_vtk_fill_box LABELS vtk)
    add_test(NAME vtk.fill_box_read COMMAND ${_vtk_driver} -- --series ${_vtk_fill_box})
    set_tests_properties(vtk.fill_box_read PROPERTIES FIXTURES_REQUIRED polygrain_vtk_fill_box LABELS vtk)
  endif()
endif()
