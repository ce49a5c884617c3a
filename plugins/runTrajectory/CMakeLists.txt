# runTrajectory (docs/activities.md): executes a trajectory file (docs/trajectory-format.md) on the robot
# through the joint driver.
relact_add_activity(runTrajectory SOURCES RunTrajectory.cpp TrajectoryReader.cpp)
if(RELACT_BUILD_TESTS)
  add_executable(runTrajectory_tests tests/RunTrajectoryTests.cpp TrajectoryReader.cpp)
  target_include_directories(runTrajectory_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(runTrajectory_tests PRIVATE relact::testing relact::sdk)
  target_compile_definitions(runTrajectory_tests PRIVATE
    RUNTRAJECTORY_PLUGIN="$<TARGET_FILE:runTrajectory>"
    RELACT_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
  add_dependencies(runTrajectory_tests runTrajectory)
  add_test(NAME plugin.runTrajectory COMMAND runTrajectory_tests)
endif()
