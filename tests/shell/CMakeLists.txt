# `relact shell` end to end: the binary on a pseudo-terminal (forkpty), and with piped input.
add_executable(shell_tests ShellTests.cpp PtyShell.cpp)
target_link_libraries(shell_tests PRIVATE doctest::doctest util)
# A folder with a file the plugin loader must refuse, for `plugins` to list.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/notaplugin)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/notaplugin/README.so "this is a text file, not a shared library\n")
target_compile_definitions(shell_tests PRIVATE
  TIMER_PLUGIN="$<TARGET_FILE:Timer>"
  FAULTY_PLUGIN="$<TARGET_FILE:Faulty>"
  NOT_A_PLUGIN_DIR="${CMAKE_CURRENT_BINARY_DIR}/notaplugin"
  RELACT_BINARY="$<TARGET_FILE:relact>"
  PROJECT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(shell_tests relact Timer Control Faulty)
add_test(NAME shell.terminal COMMAND shell_tests)
