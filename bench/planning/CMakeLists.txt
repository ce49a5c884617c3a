# The solvers on the assembly domain: success, duration, return, ms per decision and the gap to
# the exact optimum, all in one run (bench/planning/RESULTS.md).
add_executable(planning_bench planning_bench.cpp)
target_link_libraries(planning_bench PRIVATE relact::planning)
target_compile_definitions(planning_bench PRIVATE
  RELACT_PLANNING_DOMAIN="${PROJECT_SOURCE_DIR}/configs/planning/assembly.g")
