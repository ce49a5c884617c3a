# Control (docs/activities.md, thesis §4.3.1): task-space PD control through the joint driver.
relact_add_activity(Control SOURCES Control.cpp)
if(RELACT_BUILD_TESTS)
  relact_add_activity_tests(Control SOURCES tests/ControlTests.cpp
    DEFINITIONS RELACT_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs" ISOLATED)
endif()
