# A plain timing executable: it alternates the relact world and a bare Simbody loop of the same
# model in one run (same process, same core, same integrator), which is what the ratio needs.
add_executable(world_bench world_bench.cpp)
target_link_libraries(world_bench PRIVATE relact::world ${Simbody_LIBRARIES})
target_compile_options(world_bench PRIVATE -UNDEBUG)  # includes Simbody (SPEC §6)
target_compile_definitions(world_bench PRIVATE RELACT_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/configs/robots")

# Robots tried: load time, DOF, real-time factor standing still, repairs (docs/world.md).
add_executable(robots_bench robots_bench.cpp)
target_link_libraries(robots_bench PRIVATE relact::world)
