# `relact shell` end to end: the binary on a pseudo-terminal (forkpty), and with piped input.
add_executable(shell_tests ShellTests.cpp PtyShell.cpp)
target_link_libraries(shell_tests PRIVATE doctest::doctest util)
target_compile_definitions(shell_tests PRIVATE
  RELACT_BINARY="$<TARGET_FILE:relact>"
  PROJECT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(shell_tests relact Timer Control)
add_test(NAME shell COMMAND shell_tests)
