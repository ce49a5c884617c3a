# Control (docs/activities.md, thesis §4.3.1): task-space PD control through the joint driver.
relact_add_activity(Control SOURCES Control.cpp)
if(RELACT_BUILD_TESTS)
  add_executable(Control_tests tests/ControlTests.cpp)
  target_link_libraries(Control_tests PRIVATE relact::testing relact::sdk)
  target_compile_definitions(Control_tests PRIVATE
    CONTROL_PLUGIN="$<TARGET_FILE:Control>"
    RELACT_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
  add_dependencies(Control_tests Control)
  add_test(NAME plugin.Control COMMAND Control_tests)
endif()
