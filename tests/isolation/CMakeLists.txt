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
add_test(NAME isolation.faults COMMAND isolation_tests)

# Every bundled plugin's suite runs a second time with its activities in relact-worker processes
# as plugin.<Type>.isolated: relact_add_activity_tests(... ISOLATED) in the plugin's CMakeLists.
