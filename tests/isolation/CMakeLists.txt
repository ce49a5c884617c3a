# Crash isolation and the watchdog (docs/isolation.md): the fault-injection plugin and the suite
# that runs every fault in process and in a relact-worker.
relact_add_activity(Faulty SOURCES faulty/Faulty.cpp
  OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test-plugins/faulty NO_INSTALL)

add_executable(isolation_tests IsolationTests.cpp IsolatedRunTests.cpp WatchdogTests.cpp
  FatalSignalTests.cpp
  ../kernel/Subprocess.cpp)
target_include_directories(isolation_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/kernel)
target_link_libraries(isolation_tests PRIVATE relact::testing doctest::doctest)
target_compile_definitions(isolation_tests PRIVATE
  FAULTY_PLUGIN="$<TARGET_FILE:Faulty>"
  TIMER_PLUGIN="$<TARGET_FILE:Timer>"
  RELACT_BINARY="$<TARGET_FILE:relact>"
  SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(isolation_tests Faulty Timer KOMO runTrajectory relact relact-worker)
add_test(NAME isolation COMMAND isolation_tests)

# Every bundled plugin's suite a second time with its activities in relact-worker processes
# (the harness reads RELACT_ISOLATE): the same SDK, the same results.
foreach(suite Timer:Timer_tests Control:Control_tests runTrajectory:runTrajectory_tests
        KOMO:KOMO_activity_tests ObjectDetector:ObjectDetector_tests
        ContactSensor:ContactSensor_tests)
  string(REPLACE ":" ";" parts ${suite})
  list(GET parts 0 plugin)
  list(GET parts 1 executable)
  if(TARGET ${executable})
    add_test(NAME plugin.${plugin}.isolated COMMAND ${executable})
    set_tests_properties(plugin.${plugin}.isolated PROPERTIES ENVIRONMENT RELACT_ISOLATE=all)
  endif()
endforeach()
