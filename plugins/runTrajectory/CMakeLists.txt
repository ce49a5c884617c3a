# runTrajectory (docs/activities.md): executes a trajectory file (docs/trajectory-format.md) on the robot
# through the joint driver.
relact_add_activity(runTrajectory SOURCES RunTrajectory.cpp TrajectoryReader.cpp)
if(RELACT_BUILD_TESTS)
  relact_add_activity_tests(runTrajectory SOURCES tests/RunTrajectoryTests.cpp TrajectoryReader.cpp
    DEFINITIONS RELACT_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs" ISOLATED)
  target_include_directories(runTrajectory_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endif()
