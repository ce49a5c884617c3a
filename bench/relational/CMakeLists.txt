# A plain timing executable: it runs CLIPS side by side in the same run, which Google Benchmark's
# fixture model does not help with.
add_executable(relational_bench relational_bench.cpp)
# relact::kernel for the scenario reader (the YAML fact-file workload).
target_link_libraries(relational_bench PRIVATE relact::relational relact::kernel)
target_compile_definitions(relational_bench PRIVATE RELACT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
