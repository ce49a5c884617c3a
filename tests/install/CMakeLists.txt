add_test(NAME install.external_plugin
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install.external_plugin PROPERTIES TIMEOUT 600)
