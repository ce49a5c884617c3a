add_executable(KOMO_solver_tests KomoSolverTests.cpp ProblemChecksTests.cpp CollisionSamplingTests.cpp)
target_link_libraries(KOMO_solver_tests PRIVATE komo_core doctest::doctest)
target_include_directories(KOMO_solver_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/kinematics)
target_compile_definitions(KOMO_solver_tests PRIVATE
  KOMO_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs/komo")
add_test(NAME plugin.KOMO.solver COMMAND KOMO_solver_tests)

# The KOMO activity through the SDK harness: a real kernel with the 7-DOF arm.
# MessagesTests.cpp: warnings and errors that say what happened (suite "messages").
relact_add_activity_tests(KOMO SOURCES KomoActivityTests.cpp MessagesTests.cpp
  EXECUTABLE KOMO_activity_tests
  DEFINITIONS RELACT_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs" ISOLATED)

# The activity on the third-party iiwa with its STL meshes (skipped without the robots folder).
relact_add_activity_tests(KOMO SOURCES IiwaMeshesTests.cpp EXECUTABLE KOMO_iiwa_meshes_tests
  TEST_NAME plugin.KOMO.iiwa_meshes
  DEFINITIONS RELACT_THIRD_PARTY_ROBOTS="${RELACT_THIRD_PARTY_ROBOTS}")
set_tests_properties(plugin.KOMO.iiwa_meshes PROPERTIES SKIP_RETURN_CODE 77)
