add_executable(record_bench record_bench.cpp)
target_link_libraries(record_bench PRIVATE relact::kernel)
target_compile_definitions(record_bench PRIVATE SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(record_bench KOMO runTrajectory Timer Control)
