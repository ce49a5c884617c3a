add_executable(relational_tests
  main.cpp
  FactParserTest.cpp
  RelationalStateTest.cpp
  ForwardChainerTest.cpp
  RuleParserTest.cpp
  DocExampleTest.cpp
  BucketIndexTest.cpp)
target_link_libraries(relational_tests PRIVATE relact::relational doctest::doctest)
target_compile_definitions(relational_tests PRIVATE RELACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME relational_tests COMMAND relational_tests)
