# Fact sharing over Cyclone DDS (docs/sharing.md), on the loopback interface only: kernels in one
# process (share.kernels), and `relact run` processes (share.processes).
add_executable(share_tests main.cpp ShareTests.cpp LoopbackCyclone.cpp)
target_link_libraries(share_tests PRIVATE relact::kernel doctest::doctest)
target_compile_definitions(share_tests PRIVATE
  DOCS_SHARING_MD="${PROJECT_SOURCE_DIR}/docs/sharing.md")
add_test(NAME share.kernels COMMAND share_tests)
set_tests_properties(share.kernels PROPERTIES TIMEOUT 120)

add_executable(share_process_tests main.cpp TwoKernelTests.cpp LoopbackCyclone.cpp
  ${PROJECT_SOURCE_DIR}/tests/kernel/Subprocess.cpp)
target_include_directories(share_process_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/kernel)
target_link_libraries(share_process_tests PRIVATE doctest::doctest)
target_compile_definitions(share_process_tests PRIVATE
  RELACT_BINARY="$<TARGET_FILE:relact>"
  SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  DOCS_SHARING_MD="${PROJECT_SOURCE_DIR}/docs/sharing.md")
add_dependencies(share_process_tests relact ObjectDetector Control)
add_test(NAME share.processes COMMAND share_process_tests)
set_tests_properties(share.processes PROPERTIES TIMEOUT 120)
if(RELACT_TSAN)
  set_tests_properties(share.kernels share.processes PROPERTIES
    ENVIRONMENT "TSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/tsan.supp")
endif()
