# Fact sharing over loopback (docs/sharing.md): kernel-to-kernel latency and throughput, and a
# plain Cyclone DDS ping-pong of a sample of the same size, measured in the same run.
add_executable(share_bench share_bench.cpp)
target_link_libraries(share_bench PRIVATE relact::kernel)
find_package(CycloneDDS REQUIRED)
add_executable(dds_pingpong dds_pingpong.cpp)
target_link_libraries(dds_pingpong PRIVATE relact::share CycloneDDS::ddsc)
