# Test plugins live outside the bundled plugin folder so that they load only when asked for.
set(test_plugin_dir ${CMAKE_BINARY_DIR}/test-plugins)
relact_add_activity(TestActivities SOURCES plugins/TestActivities.cpp
  OUTPUT_DIRECTORY ${test_plugin_dir}/good NO_INSTALL)
relact_add_activity(Duplicate SOURCES plugins/Duplicate.cpp
  OUTPUT_DIRECTORY ${test_plugin_dir}/duplicate NO_INSTALL)
relact_add_activity(NoFactory SOURCES plugins/NoFactory.cpp
  OUTPUT_DIRECTORY ${test_plugin_dir}/nofactory NO_INSTALL)
relact_add_activity(WrongAbi SOURCES plugins/WrongAbi.cpp
  OUTPUT_DIRECTORY ${test_plugin_dir}/wrongabi NO_INSTALL)
foreach(build 1 2)
  relact_add_activity(VersionedV${build} SOURCES plugins/Versioned.cpp
    OUTPUT_DIRECTORY ${test_plugin_dir}/versioned NO_INSTALL)
  target_compile_definitions(VersionedV${build} PRIVATE VERSIONED_BUILD=${build})
endforeach()
file(MAKE_DIRECTORY ${test_plugin_dir}/notaplugin)
file(WRITE ${test_plugin_dir}/notaplugin/README.so "this is a text file, not a shared library\n")

add_executable(kernel_tests
  main.cpp
  ActivityLifecycleTests.cpp
  ActivityTableTests.cpp
  InterruptRequestsTests.cpp
  RunMonitorTests.cpp
  ScriptedEventsTests.cpp
  PluginLoaderTests.cpp
  ScenarioTests.cpp
  ScenarioFactsTests.cpp
  CommandTests.cpp
  FirstUseTests.cpp
  HotReloadTests.cpp
  SdkHeaderTests.cpp
  Subprocess.cpp)
target_link_libraries(kernel_tests PRIVATE relact::kernel relact::testing doctest::doctest)
target_link_libraries(kernel_tests PRIVATE komo_core)  # ScenarioTests: KOMO specs messages
target_compile_definitions(kernel_tests PRIVATE
  TEST_PLUGIN_DIR="${test_plugin_dir}"
  TEST_ACTIVITIES="${test_plugin_dir}/good/TestActivities.so"
  VERSIONED_V1="${test_plugin_dir}/versioned/VersionedV1.so"
  VERSIONED_V2="${test_plugin_dir}/versioned/VersionedV2.so"
  RELACT_BINARY="$<TARGET_FILE:relact>"
  SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(kernel_tests TestActivities Duplicate NoFactory WrongAbi VersionedV1 VersionedV2
  relact)
add_test(NAME kernel.core COMMAND kernel_tests)

# Realtime runs (docs/realtime.md): about 3 s of wall-clock ticking.
add_executable(realtime_tests main.cpp RealtimeTests.cpp)
target_link_libraries(realtime_tests PRIVATE relact::kernel doctest::doctest)
target_compile_definitions(realtime_tests PRIVATE RELACT_BINARY="$<TARGET_FILE:relact>"
  SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(realtime_tests relact)
add_test(NAME kernel.realtime COMMAND realtime_tests)
