# Hardened inputs (fuzz/): the saved fuzz corpus replayed through the fuzz entry points, and the
# bad-input table of docs/scenario.md checked row by row against `relact check`.
list(JOIN RELACT_FUZZ_TARGETS "," fuzz_target_list)
add_executable(fuzz_replay_tests main.cpp ReplayCorpusTests.cpp)
target_link_libraries(fuzz_replay_tests PRIVATE relact_fuzz_entries doctest::doctest)
target_compile_definitions(fuzz_replay_tests PRIVATE
  RELACT_FUZZ_CORPUS_DIR="${RELACT_FUZZ_CORPUS_DIR}"
  RELACT_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs"
  "RELACT_FUZZ_TARGET_LIST=\"${fuzz_target_list}\"")
add_test(NAME fuzz.replay COMMAND fuzz_replay_tests)

add_executable(fuzz_bad_input_tests main.cpp BadInputTableTests.cpp ../kernel/Subprocess.cpp)
target_link_libraries(fuzz_bad_input_tests PRIVATE doctest::doctest)
target_compile_definitions(fuzz_bad_input_tests PRIVATE
  RELACT_BINARY="$<TARGET_FILE:relact>"
  RELACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RELACT_BAD_INPUT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/bad-input")
add_dependencies(fuzz_bad_input_tests relact)
add_test(NAME fuzz.bad_input COMMAND fuzz_bad_input_tests)

add_executable(fuzz_regression_tests main.cpp ParserRegressionTests.cpp)
target_link_libraries(fuzz_regression_tests PRIVATE relact_fuzz_entries doctest::doctest)
add_test(NAME fuzz.regressions COMMAND fuzz_regression_tests)
