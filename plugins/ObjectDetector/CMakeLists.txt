# ObjectDetector (a simulated sensor, docs/sensors.md): objects, noisy poses and (on X Y).
relact_add_activity(ObjectDetector SOURCES ObjectDetector.cpp DetectorParams.cpp Resting.cpp)
if(RELACT_BUILD_TESTS)
  add_executable(ObjectDetector_tests
    tests/ObjectDetectorTests.cpp tests/RestingTests.cpp tests/SensorsDocTests.cpp Resting.cpp)
  target_include_directories(ObjectDetector_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(ObjectDetector_tests PRIVATE relact::testing relact::sdk)
  target_compile_definitions(ObjectDetector_tests PRIVATE
    OBJECTDETECTOR_PLUGIN="$<TARGET_FILE:ObjectDetector>"
    CONTACTSENSOR_PLUGIN="$<TARGET_FILE:ContactSensor>"
    CONTROL_PLUGIN="$<TARGET_FILE:Control>"
    RELACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RELACT_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
  add_dependencies(ObjectDetector_tests ObjectDetector ContactSensor Control)
  add_test(NAME plugin.ObjectDetector COMMAND ObjectDetector_tests)
endif()
