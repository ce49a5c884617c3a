add_executable(isolation_bench isolation_bench.cpp)
target_link_libraries(isolation_bench PRIVATE relact::kernel)
target_compile_definitions(isolation_bench PRIVATE
  NOOP_PLUGIN="${CMAKE_BINARY_DIR}/bench-plugins/Noop.so"
  FAULTY_PLUGIN="${CMAKE_BINARY_DIR}/test-plugins/faulty/Faulty.so")
add_dependencies(isolation_bench Noop relact-worker)
if(TARGET Faulty)
  add_dependencies(isolation_bench Faulty)
endif()
