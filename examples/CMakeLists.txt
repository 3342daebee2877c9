# One program per figure or table of the paper, plus teaching examples. Each examples/<name>.cpp becomes the
# executable <name>, and a ctest smoke test runs it at smoke fidelity (the tiny preset: every code path in
# seconds; the geometry examples treat it as quick) into the build tree.
file(GLOB polygrain_examples CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src IN LISTS polygrain_examples)
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE polygrain::polygrain)
  polygrain_set_warnings(${name} BOOST_OVERLAY)
  add_test(NAME example.${name}
           COMMAND ${name} --fidelity smoke --out ${PROJECT_BINARY_DIR}/example-out/${name})
endforeach()

# The reproduction runner on the tiny preset: every figure example at smoke fidelity through
# scripts/reproduce.sh (gnuplot included) and scripts/report.sh, which fails if an example fails, draws no figure or
# writes no summary.json. The smoke grid has too few states for some fits, so their NaN is allowed here (and
# counted in the report); at quick and paper fidelity a non-finite compared number fails the run. Not a timing test.
find_program(POLYGRAIN_BASH bash)
find_program(POLYGRAIN_GNUPLOT gnuplot)
if(POLYGRAIN_BASH AND POLYGRAIN_GNUPLOT)
  add_test(NAME reproduction.smoke
           COMMAND ${POLYGRAIN_BASH} ${PROJECT_SOURCE_DIR}/scripts/reproduce.sh
                   --examples-dir ${CMAKE_CURRENT_BINARY_DIR} --out-root ${PROJECT_BINARY_DIR}/reproduction-smoke
                   --fidelity smoke --threads 2
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(reproduction.smoke PROPERTIES ENVIRONMENT "POLYGRAIN_SKIP_SETUP=1;POLYGRAIN_REPORT_ALLOW_NONFINITE=1" TIMEOUT 900)
endif()
