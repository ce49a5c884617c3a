# relact_world: the Simbody world (SPEC §6). Simbody's headers stay in the .cpp files and the
# internal headers (SimbodyRobot.h, JointDriver.h, ContactForce.h); the public ones are Eigen-only.
add_library(relact_world STATIC
  WorldSpec.cpp
  UrdfRobot.cpp
  InertiaRepair.cpp
  ConvexHull.cpp
  SimbodyRobot.cpp
  JointDriver.cpp
  ContactForce.cpp
  FreeObjectSleep.cpp
  SimWorld.cpp)
add_library(relact::world ALIAS relact_world)
relact_kernel_include_root(relact_world world)
# Simbody's imported targets carry its include directory; mark it SYSTEM so its warnings stay out.
target_include_directories(relact_world SYSTEM PUBLIC ${Simbody_INCLUDE_DIR})
target_link_libraries(relact_world
  PUBLIC relact::sdk relact_common yaml-cpp Eigen3::Eigen
  PRIVATE ${Simbody_LIBRARIES} urdfdom::urdfdom_model Qhull::qhull_r)
# Debian's Simbody 3.7 changes class layouts under NDEBUG (segfault in realizeTopology, SPEC §6):
# everything that includes Simbody is built with NDEBUG undefined.
target_compile_options(relact_world PRIVATE -UNDEBUG)
