// The floor: a ground plane at z = 0 with contact, on by default, `world.floor: false` removes it.
#include <doctest/doctest.h>

#include <sstream>

#include "WorldTestUtil.h"

using namespace relact;
using namespace relact::internal;

namespace {

/// A 10 cm cube standing with its centre 3 cm beyond the edge of a 0.4 m high table: it tips
/// over the edge and falls.
std::string tippingCube(bool floor) {
  return std::string("floor: ") + (floor ? "true" : "false") + R"(
objects:
  - { name: table, shape: box, size: [0.6, 0.6, 0.4], pos: [0, 0, 0.2], fixed: true }
  - { name: cube,  shape: box, size: [0.1, 0.1, 0.1], pos: [0.33, 0, 0.45], mass: 0.5 }
)";
}

}  // namespace

TEST_SUITE("world.robots") {
  TEST_CASE("a cube knocked off the table comes to rest on the floor; without floor it falls on") {
    for (bool floor : {true, false}) {
      CAPTURE(floor);
      auto world = SimWorld::create(relact::test::parseWorld(tippingCube(floor)));
      CHECK(world->floor().has_value() == floor);
      world->advanceTo(3.0);
      const Eigen::Vector3d p = world->object("cube")->pose.translation();
      CHECK(p.x() > 0.3);  // it went over the edge
      if (!floor) {
        CHECK(p.z() < -5);
        continue;
      }
      CHECK(p.z() == doctest::Approx(0.05).epsilon(0.2));  // resting on a face, centre 5 cm up
      world->advanceTo(3.5);
      const Eigen::Vector3d later = world->object("cube")->pose.translation();
      CHECK((later - p).norm() < 2e-3);  // at rest
      bool onFloor = false;
      for (const ContactInfo& c : world->contacts()) onFloor |= c.bodyA == "cube" && c.bodyB == "floor";
      CHECK(onFloor);
    }
  }

  TEST_CASE("the floor is not a scenario object, and world.floor must be a boolean") {
    auto world = SimWorld::create(relact::test::parseWorld(tippingCube(true)));
    CHECK(world->objects().size() == 2);
    CHECK(world->floor()->name == "floor");
    CHECK(world->floor()->pose.translation().z() + world->floor()->shape.size.z() / 2 ==
          doctest::Approx(0.0));
    CHECK_THROWS_WITH(relact::test::parseWorld("floor: maybe"),
                      doctest::Contains("world.floor must be true or false"));
  }
}

namespace {

/// A floating-base robot: a 10 kg box body on four sphere feet, with a 1 kg arm on a pin.
const char* kWalkerUrdf = R"(<robot name="walker">
  <link name="world"/>
  <joint name="free" type="floating"><parent link="world"/><child link="body"/><origin xyz="0 0 0.3"/></joint>
  <link name="body">
    <inertial><mass value="10"/><inertia ixx="0.083" ixy="0" ixz="0" iyy="0.142" iyz="0" izz="0.208"/></inertial>
    <collision><origin xyz="0.17 0.12 -0.1"/><geometry><sphere radius="0.03"/></geometry></collision>
    <collision><origin xyz="0.17 -0.12 -0.1"/><geometry><sphere radius="0.03"/></geometry></collision>
    <collision><origin xyz="-0.17 0.12 -0.1"/><geometry><sphere radius="0.03"/></geometry></collision>
    <collision><origin xyz="-0.17 -0.12 -0.1"/><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <joint name="shoulder" type="revolute"><parent link="body"/><child link="arm"/>
    <origin xyz="0 0 0.05"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="50" velocity="2"/></joint>
  <link name="arm">
    <inertial><origin xyz="0 0 0.15"/><mass value="1"/><inertia ixx="0.008" ixy="0" ixz="0" iyy="0.008" iyz="0" izz="0.001"/></inertial>
    <collision><origin xyz="0 0 0.15"/><geometry><cylinder radius="0.03" length="0.3"/></geometry></collision>
  </link>
</robot>)";

}  // namespace

TEST_SUITE("world.robots") {
  TEST_CASE("a floating-base robot falls onto the floor and stands on its feet; its pose is state") {
    const relact::test::TempFile urdf("walker.urdf", kWalkerUrdf);
    for (bool floor : {true, false}) {
      CAPTURE(floor);
      auto world = SimWorld::create(relact::test::parseWorld(
          "floor: " + std::string(floor ? "true" : "false") + "\nrobot: { urdf: " + urdf.path() +
          ", q0: [0.3] }"));
      Robot& robot = *world->robot();
      CHECK(robot.dof() == 1);  // the base pose is not a commanded joint
      CHECK(robot.model().linkNames()[robot.model().floatingLink()] == "body");
      CHECK(robot.state().basePose.translation().z() == doctest::Approx(0.3));
      world->advanceTo(2.0);
      const RobotState s = robot.state();
      if (!floor) {
        CHECK(s.basePose.translation().z() < -10);
        continue;
      }
      // Feet 10 cm below the body's centre, 3 cm radius: the body rests at 13 cm, level.
      CHECK(s.basePose.translation().z() == doctest::Approx(0.13).epsilon(0.05));
      CHECK(s.basePose.linear().col(2).z() > 0.999);
      CHECK(s.baseVelocity.norm() < 0.02);
      CHECK(s.q[0] == doctest::Approx(0.3).epsilon(0.05));  // the driver holds the arm
      // Kinematics follow the free base: the arm's tip from the state's base pose.
      KinematicData data = robot.model().createData();
      data.floatingBase = s.basePose;
      robot.model().forwardKinematics(s.q, data);
      const int arm = robot.model().frameId("arm");
      const Eigen::Vector3d shoulder = robot.model().framePose(data, arm).translation();
      CHECK((shoulder - s.basePose * Eigen::Vector3d(0, 0, 0.05)).norm() < 1e-9);
    }
  }
}

TEST_SUITE("world.robots") {
  TEST_CASE("docs/world.md's world: reference parses, with the floor and inertia repair keys") {
    std::ifstream in(std::string(RELACT_DOCS_DIR) + "/world.md");
    REQUIRE(in);
    std::stringstream text;
    text << in.rdbuf();
    const std::string doc = text.str();
    const std::size_t start = doc.find("```yaml\nworld:");
    REQUIRE(start != std::string::npos);
    const std::size_t body = start + 8, end = doc.find("```", body);
    const YAML::Node node = YAML::Load(doc.substr(body, end - body));
    const WorldSpec spec = parseWorldSpec(node["world"], std::string(RELACT_DOCS_DIR) + "/x.yaml");
    CHECK(spec.floor);
    REQUIRE(spec.robot);
    CHECK(spec.robot->repairInertia);
    CHECK(spec.objects.size() == 3);
  }
}

TEST_SUITE("world.robots") {
  TEST_CASE("floating_base: true frees a URDF whose root is the robot's body") {
    std::string text = kWalkerUrdf;
    // The walker without its world link and floating joint: the root is the body.
    text.erase(text.find("  <link name=\"world\"/>"), text.find("  <link name=\"body\">") -
                                                            text.find("  <link name=\"world\"/>"));
    const relact::test::TempFile urdf("rootbody.urdf", text);
    for (bool floating : {false, true}) {
      CAPTURE(floating);
      auto world = SimWorld::create(relact::test::parseWorld(
          "robot: { urdf: " + urdf.path() + ", base: { pos: [0, 0, 0.3] }, floating_base: " +
          (floating ? "true" : "false") + " }"));
      const KinematicModel& model = world->robot()->model();
      CHECK(model.dof() == 1);
      CHECK((model.floatingLink() >= 0) == floating);
      world->advanceTo(1.0);
      const double z = world->robot()->state().basePose.translation().z();
      CHECK(z == doctest::Approx(floating ? 0.13 : 0.3).epsilon(0.05));  // on its feet, or held
    }
  }
}
