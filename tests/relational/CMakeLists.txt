add_executable(relational_tests
  main.cpp
  FactParserTests.cpp
  RelationalStateTests.cpp
  ForwardChainerTests.cpp
  RuleParserTests.cpp
  DocExampleTests.cpp
  BucketIndexTests.cpp)
target_link_libraries(relational_tests PRIVATE relact::relational doctest::doctest)
target_compile_definitions(relational_tests PRIVATE RELACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME relational.engine COMMAND relational_tests)
