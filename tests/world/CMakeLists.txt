# World tests (issue 4). They include Simbody (to compare against its kinematics), so they are
# built like relact_world: C++17, NDEBUG undefined.
add_executable(test_world
  main.cpp
  test_world_spec.cpp
  test_urdf.cpp
  test_kinematics_vs_simbody.cpp
  test_dynamics.cpp
  test_contact.cpp
  test_inertia_repair.cpp
  test_floor.cpp
  test_meshes.cpp
  GeometryTests.cpp
  MarkerTests.cpp
  VisualCollisionTests.cpp
  BlocksWorldTests.cpp)
target_link_libraries(test_world PRIVATE relact::world ${Simbody_LIBRARIES} doctest::doctest
                                         Threads::Threads)
target_compile_options(test_world PRIVATE -UNDEBUG)
target_compile_definitions(test_world PRIVATE
  RELACT_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/configs/robots"
  RELACT_THIRD_PARTY_ROBOTS="${RELACT_THIRD_PARTY_ROBOTS}"
  RELACT_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
foreach(suite spec urdf kinematics dynamics contact robots geometry blocks)
  add_test(NAME world.${suite} COMMAND test_world --test-suite=world.${suite})
endforeach()
