# The docs stand alone in a clone (no link or path outside the repository, no reference to a
# spec that is not shipped), and their examples are the files the tests build and run.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME docs.stand_alone
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_docs.py ${PROJECT_SOURCE_DIR})

# docs/sdk.md's kinematics example, built as a plugin and run on the shipped arm.
relact_add_activity(FramePosition SOURCES ${PROJECT_SOURCE_DIR}/docs/examples/FramePosition.cpp
  OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/test-plugins/docs NO_INSTALL)
add_executable(docs_example_tests FramePositionTests.cpp)
target_link_libraries(docs_example_tests PRIVATE relact::testing)
target_compile_definitions(docs_example_tests PRIVATE
  FRAMEPOSITION_PLUGIN="$<TARGET_FILE:FramePosition>"
  RELACT_CONFIGS_DIR="${PROJECT_SOURCE_DIR}/configs")
add_dependencies(docs_example_tests FramePosition)
add_test(NAME docs.sdk_example COMMAND docs_example_tests)
