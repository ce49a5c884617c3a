# ObjectDetector (a simulated sensor, docs/sensors.md): objects, noisy poses and (on X Y).
relact_add_activity(ObjectDetector SOURCES ObjectDetector.cpp DetectorParams.cpp Resting.cpp)
if(RELACT_BUILD_TESTS)
  relact_add_activity_tests(ObjectDetector
    SOURCES tests/ObjectDetectorTests.cpp tests/RestingTests.cpp tests/SensorsDocTests.cpp Resting.cpp
    PLUGINS ContactSensor Control
    DEFINITIONS RELACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                RELACT_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs"
    ISOLATED)
  target_include_directories(ObjectDetector_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endif()
