# The decision-theoretic layer: the .g domain reader, the RAP simulator and its solvers
# (docs/planning.md).
add_library(relact_planning STATIC
  AtomTable.cpp
  DomainReader.cpp
  EpisodeRunner.cpp
  ExactSolver.cpp
  MctsSolver.cpp
  MonteCarloSolver.cpp
  PlanningState.cpp
  RapSimulator.cpp
  Solver.cpp)
add_library(relact::planning ALIAS relact_planning)
relact_kernel_include_root(relact_planning planning)
target_link_libraries(relact_planning PUBLIC relact::relational relact_common)
target_compile_features(relact_planning PUBLIC cxx_std_17)
