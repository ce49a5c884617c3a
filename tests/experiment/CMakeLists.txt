# End-to-end tests of the reference experiment (SPEC §9, configs/experiment): each variant runs
# the relact binary as a child process and checks the exit code and the order of the facts in
# its --events JSONL.
add_executable(experiment_tests ExperimentTests.cpp ${PROJECT_SOURCE_DIR}/tests/kernel/Subprocess.cpp)
target_include_directories(experiment_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/kernel)
target_link_libraries(experiment_tests PRIVATE doctest::doctest)
target_compile_definitions(experiment_tests PRIVATE
  RELACT_BINARY="$<TARGET_FILE:relact>"
  EXPERIMENT_DIR="${PROJECT_SOURCE_DIR}/configs/experiment")
add_dependencies(experiment_tests relact KOMO runTrajectory Timer)
add_test(NAME experiment.reference COMMAND experiment_tests)
# The same variants with every activity in a relact-worker process: the same outcomes.
add_test(NAME experiment.isolated COMMAND experiment_tests)
set_tests_properties(experiment.isolated PROPERTIES ENVIRONMENT RELACT_ISOLATE=all)
add_dependencies(experiment_tests relact-worker)

# The reach around the obstacle on the third-party iiwa with its STL meshes (skipped without it).
add_executable(experiment_iiwa_meshes_tests MeshedIiwaTests.cpp
  ${PROJECT_SOURCE_DIR}/tests/kernel/Subprocess.cpp)
target_include_directories(experiment_iiwa_meshes_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/kernel)
target_link_libraries(experiment_iiwa_meshes_tests PRIVATE doctest::doctest)
target_compile_definitions(experiment_iiwa_meshes_tests PRIVATE
  RELACT_BINARY="$<TARGET_FILE:relact>"
  KOMO_CONFIG_DIR="${PROJECT_SOURCE_DIR}/configs/komo"
  RELACT_THIRD_PARTY_ROBOTS="${RELACT_THIRD_PARTY_ROBOTS}")
add_dependencies(experiment_iiwa_meshes_tests relact KOMO runTrajectory ContactSensor)
add_test(NAME experiment.iiwa_meshes COMMAND experiment_iiwa_meshes_tests)
set_tests_properties(experiment.iiwa_meshes PROPERTIES SKIP_RETURN_CODE 77)
