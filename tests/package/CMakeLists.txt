set(_stage ${PROJECT_BINARY_DIR}/package-stage)
add_test(NAME package.install
         COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${_stage})
set_tests_properties(package.install PROPERTIES FIXTURES_SETUP polygrain_stage)
