# ContactSensor (a simulated sensor, docs/sensors.md): (contact LINK OBJ) from the world.
relact_add_activity(ContactSensor SOURCES ContactSensor.cpp ContactParams.cpp)
if(RELACT_BUILD_TESTS)
  add_executable(ContactSensor_tests tests/ContactSensorTests.cpp)
  target_link_libraries(ContactSensor_tests PRIVATE relact::testing relact::sdk)
  target_compile_definitions(ContactSensor_tests PRIVATE
    CONTACTSENSOR_PLUGIN="$<TARGET_FILE:ContactSensor>"
    CONTROL_PLUGIN="$<TARGET_FILE:Control>"
    RELACT_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
  add_dependencies(ContactSensor_tests ContactSensor Control)
  add_test(NAME plugin.ContactSensor COMMAND ContactSensor_tests)
endif()
