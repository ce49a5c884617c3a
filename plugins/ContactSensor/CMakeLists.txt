# ContactSensor (a simulated sensor, docs/sensors.md): (contact LINK OBJ) from the world.
relact_add_activity(ContactSensor SOURCES ContactSensor.cpp ContactParams.cpp)
if(RELACT_BUILD_TESTS)
  relact_add_activity_tests(ContactSensor SOURCES tests/ContactSensorTests.cpp PLUGINS Control
    DEFINITIONS RELACT_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs" ISOLATED)
endif()
