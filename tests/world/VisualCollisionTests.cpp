// A URDF's visual and collision geometry are kept apart: the visual mesh (with its own origin)
// is for viewers only; contact and the planners' distances use the collision elements.
#include <doctest/doctest.h>

#include "WorldTestUtil.h"
#include "world/UrdfRobot.h"

using namespace relact;
using namespace relact::internal;

namespace {

/// A 10 cm tetrahedron, ascii STL.
const char* kTetrahedron = R"(solid t
facet normal 0 0 -1
outer loop
vertex 0 0 0
vertex 0.1 0 0
vertex 0 0.1 0
endloop
endfacet
facet normal 0 -1 0
outer loop
vertex 0 0 0
vertex 0 0 0.1
vertex 0.1 0 0
endloop
endfacet
facet normal -1 0 0
outer loop
vertex 0 0 0
vertex 0 0.1 0
vertex 0 0 0.1
endloop
endfacet
facet normal 1 1 1
outer loop
vertex 0.1 0 0
vertex 0 0 0.1
vertex 0 0.1 0
endloop
endfacet
endsolid t
)";

/// The hand looks like a mesh 0.3 m above its frame and collides as a 6 cm cube at its frame.
std::string handUrdf(const std::string& meshPath) {
  return R"(<robot name="h"><link name="base"/>
  <joint name="j" type="prismatic"><parent link="base"/><child link="hand"/>
    <origin xyz="0 0 1"/><axis xyz="1 0 0"/><limit lower="-1" upper="1" effort="100" velocity="1"/></joint>
  <link name="hand">
    <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <visual><origin xyz="0 0 0.3" rpy="0 0 1.5"/><geometry><mesh filename=")" +
         meshPath + R"(" scale="2 2 2"/></geometry></visual>
    <collision><geometry><box size="0.06 0.06 0.06"/></geometry></collision>
  </link></robot>)";
}

}  // namespace

TEST_SUITE("world.urdf") {
  TEST_CASE("visual meshes keep their own origin and scale; only collision elements collide") {
    const relact::test::TempFile mesh("hand.stl", kTetrahedron);
    const relact::test::TempFile urdf("hand.urdf", handUrdf(mesh.path()));
    const RobotDescription robot = loadRobotDescription(urdf.path());
    const auto model = buildKinematicModel(robot, {});
    REQUIRE(model->visuals().size() == 1);
    const LinkVisual& visual = model->visuals()[0];
    CHECK(visual.isMesh);
    CHECK(visual.meshFile == mesh.path());
    CHECK(visual.pose.translation().z() == doctest::Approx(0.3));
    CHECK(visual.meshScale.x() == doctest::Approx(2));
    // The collision bodies bound the cube at the frame, nothing near the visual mesh.
    int handBodies = 0;
    for (const CollisionBody& b : model->collisionBodies()) {
      if (model->linkNames()[b.link] != "hand") continue;
      ++handBodies;
      CHECK(std::abs(b.a.z()) < 0.05);
      CHECK(std::abs(b.b.z()) < 0.05);
      CHECK(b.radius < 0.06);
    }
    CHECK(handBodies == 1);
    CHECK(robot.links[1].hulls.empty());  // the visual mesh was not made a collision hull
    // In the simulation: an object where the visual is is not touched; one at the cube is.
    for (double z : {1.3, 1.0}) {
      CAPTURE(z);
      char objects[160];
      std::snprintf(objects, sizeof objects,
                    "objects:\n  - { name: probe, shape: sphere, radius: 0.05, pos: [0, 0, %.3f], "
                    "fixed: true }\n", z + 0.095);
      const std::string yaml =
          "floor: false\ngravity: 0\nrobot:\n  urdf: " + urdf.path() + "\n" + objects;
      auto world = SimWorld::create(relact::test::parseWorld(yaml));
      world->advanceTo(0.01);
      bool touching = false;
      for (const ContactInfo& c : world->contacts()) touching |= c.bodyA == "hand";
      CHECK(touching == (z == 1.0));
    }
  }
}
