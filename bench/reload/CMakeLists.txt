# Hot-reload benchmarks: spinner pause while a plugin with 10 live instances is reloaded, and
# the time to load a plugin against a bare Boost.DLL load. Uses the Noop plugin of bench/kernel.
add_executable(reload_bench reload_bench.cpp)
target_link_libraries(reload_bench PRIVATE relact::kernel Boost::filesystem)
target_compile_definitions(reload_bench PRIVATE NOOP_PLUGIN="${CMAKE_BINARY_DIR}/bench-plugins/Noop.so")
add_dependencies(reload_bench Noop)
