add_executable(KOMO_solver_tests KomoSolverTests.cpp)
target_link_libraries(KOMO_solver_tests PRIVATE komo_core doctest::doctest)
target_include_directories(KOMO_solver_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/kinematics)
target_compile_definitions(KOMO_solver_tests PRIVATE
  KOMO_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs/komo")
add_test(NAME plugin.KOMO.solver COMMAND KOMO_solver_tests)

# The KOMO activity through the SDK harness: a real kernel with the 7-DOF arm.
relact_add_activity_tests(KOMO SOURCES KomoActivityTests.cpp EXECUTABLE KOMO_activity_tests
  DEFINITIONS RELACT_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs" ISOLATED)
