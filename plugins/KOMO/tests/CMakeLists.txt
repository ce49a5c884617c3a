add_executable(test_komo test_komo.cpp ProblemChecksTests.cpp CollisionSamplingTests.cpp)
target_link_libraries(test_komo PRIVATE komo_core doctest::doctest)
target_include_directories(test_komo PRIVATE ${PROJECT_SOURCE_DIR}/tests/kinematics)
target_compile_definitions(test_komo PRIVATE
  KOMO_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs/komo")
add_test(NAME KOMO COMMAND test_komo)

# The KOMO activity through the SDK harness: a real kernel with the 7-DOF arm.
add_executable(KOMO_activity_tests KomoActivityTests.cpp MessagesTests.cpp)
target_link_libraries(KOMO_activity_tests PRIVATE relact::testing relact::sdk)
target_compile_definitions(KOMO_activity_tests PRIVATE
  KOMO_PLUGIN="$<TARGET_FILE:KOMO>"
  RELACT_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
add_dependencies(KOMO_activity_tests KOMO)
add_test(NAME plugin.KOMO COMMAND KOMO_activity_tests --test-suite-exclude=messages)
# Warnings and errors that say what happened (MessagesTests.cpp).
add_test(NAME plugin.KOMO.messages COMMAND KOMO_activity_tests --test-suite=messages)

# The activity on the third-party iiwa with its STL meshes (skipped without the robots folder).
add_executable(KOMO_iiwa_meshes_tests IiwaMeshesTests.cpp)
target_link_libraries(KOMO_iiwa_meshes_tests PRIVATE relact::testing relact::sdk)
target_compile_definitions(KOMO_iiwa_meshes_tests PRIVATE
  KOMO_PLUGIN="$<TARGET_FILE:KOMO>"
  RELACT_THIRD_PARTY_ROBOTS="${RELACT_THIRD_PARTY_ROBOTS}")
add_dependencies(KOMO_iiwa_meshes_tests KOMO)
add_test(NAME plugin.KOMO.iiwa_meshes COMMAND KOMO_iiwa_meshes_tests)
set_tests_properties(plugin.KOMO.iiwa_meshes PROPERTIES SKIP_RETURN_CODE 77)
