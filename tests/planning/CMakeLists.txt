add_executable(planning_tests
  main.cpp
  DomainReaderTests.cpp
  RapSimulatorTests.cpp
  SolverTests.cpp
  CamSchemeTests.cpp
  PlanCommandTests.cpp
  PlannerActivityTests.cpp
  DocExampleTests.cpp)
target_link_libraries(planning_tests PRIVATE relact::planning doctest::doctest)
target_compile_definitions(planning_tests PRIVATE
  RELACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RELACT_BINARY="$<TARGET_FILE:relact>")
add_dependencies(planning_tests relact Control)
foreach(suite reader simulator solvers cam command planner)
  add_test(NAME planning.${suite} COMMAND planning_tests --test-suite=planning.${suite})
endforeach()
