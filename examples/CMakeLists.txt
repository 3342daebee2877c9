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
