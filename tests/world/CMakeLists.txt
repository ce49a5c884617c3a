# World tests (issue 4). They include Simbody (to compare against its kinematics), so they are
# built like relact_world: C++17, NDEBUG undefined.
add_executable(world_tests
  main.cpp
  WorldSpecTests.cpp
  UrdfTests.cpp
  KinematicsVsSimbodyTests.cpp
  DynamicsTests.cpp
  ContactTests.cpp
  InertiaRepairTests.cpp
  FloorTests.cpp
  MeshTests.cpp
  GeometryTests.cpp
  MarkerTests.cpp
  VisualCollisionTests.cpp
  BlocksWorldTests.cpp
  StackStabilityTests.cpp
  SleepTests.cpp)
target_link_libraries(world_tests PRIVATE relact::world ${Simbody_LIBRARIES} doctest::doctest
                                         Threads::Threads)
target_compile_options(world_tests PRIVATE -UNDEBUG)
target_compile_definitions(world_tests PRIVATE
  RELACT_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/configs/robots"
  RELACT_THIRD_PARTY_ROBOTS="${RELACT_THIRD_PARTY_ROBOTS}"
  RELACT_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
foreach(suite spec urdf kinematics dynamics contact robots geometry blocks stack sleep)
  add_test(NAME world.${suite} COMMAND world_tests --test-suite=world.${suite})
endforeach()
