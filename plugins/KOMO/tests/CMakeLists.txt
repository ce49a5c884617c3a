add_executable(test_komo test_komo.cpp)
target_link_libraries(test_komo PRIVATE komo_core doctest::doctest)
target_include_directories(test_komo PRIVATE ${PROJECT_SOURCE_DIR}/tests/kinematics)
target_compile_definitions(test_komo PRIVATE
  KOMO_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs/komo")
add_test(NAME KOMO COMMAND test_komo)

# The KOMO activity through the SDK harness: a real kernel with the 7-DOF arm.
add_executable(KOMO_activity_tests KomoActivityTests.cpp)
target_link_libraries(KOMO_activity_tests PRIVATE relact::testing relact::sdk)
target_compile_definitions(KOMO_activity_tests PRIVATE
  KOMO_PLUGIN="$<TARGET_FILE:KOMO>"
  RELACT_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
add_dependencies(KOMO_activity_tests KOMO)
add_test(NAME plugin.KOMO COMMAND KOMO_activity_tests)
