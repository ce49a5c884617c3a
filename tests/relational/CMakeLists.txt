add_executable(relational_tests
  main.cpp
  FactParserTests.cpp
  FactPatternTests.cpp
  RelationalStateTests.cpp
  ForwardChainerTests.cpp
  RuleParserTests.cpp
  DocExampleTests.cpp
  BucketIndexTests.cpp
  SymbolTableTests.cpp
  FactFileLoaderTests.cpp
  YamlFactListTests.cpp)
target_link_libraries(relational_tests PRIVATE relact::relational doctest::doctest)
target_compile_definitions(relational_tests PRIVATE RELACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME relational.engine COMMAND relational_tests)

# The fact pattern as every consumer uses it (state, kernel run, shell filter, share filter),
# and the SDK's state names.
add_executable(pattern_tests
  main.cpp
  PatternAgreementTests.cpp
  StateNameTests.cpp
  ${PROJECT_SOURCE_DIR}/kernel/cli/ShellTimelineFilter.cpp)
target_link_libraries(pattern_tests PRIVATE relact::kernel doctest::doctest)
# The shell's filter is the cli's (built into the relact command, not a library).
target_include_directories(pattern_tests PRIVATE ${CMAKE_BINARY_DIR}/include-roots/cli)
add_test(NAME relational.pattern COMMAND pattern_tests --test-suite=pattern)
add_test(NAME sdk.state_names COMMAND pattern_tests --test-suite=state_names)
