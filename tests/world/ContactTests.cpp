// Contact between the robot's links and the scenario's objects, and between objects.
#include <doctest/doctest.h>

#include "WorldTestUtil.h"

using namespace relact;
using namespace relact::internal;

namespace {

WorldSpec planarWithBox(bool withBox) {
  // planar2 swings below its base: no floor, so that only the box can stop it.
  std::string yaml =
      "floor: false\nrobot:\n  urdf: " + relact::test::robotPath("planar2.urdf") + "\n  q0: [0, 0]\nobjects:\n";
  // The box top is at z = -0.05; the horizontal arm (shoulder at z = 0.1) swings down into it.
  yaml += withBox ? "  - { name: block, shape: box, size: [0.3, 0.4, 0.2], pos: [0.7, 0, -0.15], "
                    "fixed: true }\n"
                  : "  []\n";
  if (!withBox) yaml = yaml.substr(0, yaml.find("objects:"));
  return relact::test::parseWorld(yaml);
}

/// Lowest point of the robot's collision bodies (what contact acts on).
double lowestPoint(const SimWorld& world, const Robot& robot) {
  const KinematicModel& model = robot.model();
  KinematicData data = model.createData();
  model.forwardKinematics(robot.state().q, data);
  double lowest = 1e9;
  for (const CollisionBody& body : model.collisionBodies()) {
    if (body.link == 0) continue;
    for (const Eigen::Vector3d& p : {body.a, body.b})
      lowest = std::min(lowest, (data.linkPose[body.link] * p).z() - body.radius);
  }
  (void)world;
  return lowest;
}

}  // namespace

TEST_SUITE("world.contact") {
  TEST_CASE("planar2 driven into a fixed box stops at it; without the box it goes through") {
    const Eigen::Vector2d target(0.8, 0.0);
    for (bool withBox : {false, true}) {
      auto world = SimWorld::create(planarWithBox(withBox));
      Robot& robot = *world->robot();
      robot.setReference(target, Eigen::VectorXd());
      world->advanceTo(2.0);
      CAPTURE(withBox);
      if (!withBox) {
        CHECK(robot.state().q[0] == doctest::Approx(0.8).epsilon(1e-3));
        continue;
      }
      CHECK(robot.state().q[0] < 0.4);                   // stopped well before the target
      CHECK(lowestPoint(*world, robot) > -0.05 - 0.01);  // at most 1 cm into the box
      bool touching = false;
      for (const ContactInfo& c : world->contacts()) touching |= c.bodyB == "block";
      CHECK(touching);
    }
  }

  TEST_CASE("arm7 swung into a fixed box stops at it") {
    std::string yaml = "robot:\n  urdf: " + relact::test::robotPath("arm7.urdf") +
                       "\n  q0: [0, 0, 0, 0, 0, 0, 0]\nobjects:\n"
                       "  - { name: wall, shape: box, size: [0.2, 0.4, 0.4], pos: [0.6, 0, 0.5], "
                       "fixed: true }\n";
    auto world = SimWorld::create(relact::test::parseWorld(yaml));
    Robot& robot = *world->robot();
    Eigen::VectorXd target = Eigen::VectorXd::Zero(7);
    target[1] = 1.2;  // tilt the straight arm towards +x, through the wall
    robot.setReference(target, Eigen::VectorXd());
    world->advanceTo(3.0);
    const RobotState s = robot.state();
    CHECK(s.q[1] < 1.0);
    CHECK(s.q[1] > 0.5);
    double deepest = 0;
    for (const ContactInfo& c : world->contacts())
      if (c.bodyB == "wall") deepest = std::max(deepest, c.depth);
    CHECK(deepest > 0);
    CHECK(deepest < 0.01);
    CHECK(s.qdot.cwiseAbs().maxCoeff() < 0.05);  // at rest against it, not rattling
  }

  TEST_CASE("a link that starts deep inside a fixed object is warned about, naming both") {
    auto world = SimWorld::create(planarWithBox(true));
    for (const std::string& w : world->warnings()) CHECK(w.find("starts") == std::string::npos);
    // The same box raised into the horizontal arm (shoulder at z = 0.1).
    std::string yaml = "robot:\n  urdf: " + relact::test::robotPath("planar2.urdf") +
                       "\n  q0: [0, 0]\nobjects:\n"
                       "  - { name: block, shape: box, size: [0.3, 0.4, 0.2], pos: [0.7, 0, 0.1], "
                       "fixed: true }\n";
    auto inside = SimWorld::create(relact::test::parseWorld(yaml));
    bool warned = false;
    for (const std::string& w : inside->warnings())
      warned = warned || (w.find("inside object 'block'") != std::string::npos &&
                          w.find("' starts ") != std::string::npos);
    CHECK(warned);
  }

  TEST_CASE("free objects resting on a table stay there") {
    const WorldSpec spec = relact::test::parseWorld(R"(
objects:
  - { name: table, shape: box,      size: [1.2, 0.8, 0.05], pos: [0.5, 0, 0.0], fixed: true }
  - { name: objA,  shape: sphere,   radius: 0.03,           pos: [0.55, 0.25, 0.055] }
  - { name: cube,  shape: box,      size: [0.05, 0.05, 0.05], pos: [0.3, -0.2, 0.05] }
  - { name: can,   shape: cylinder, radius: 0.03, length: 0.12, pos: [0.7, -0.1, 0.085], mass: 0.3 }
)");
    auto world = SimWorld::create(spec);
    world->advanceTo(3.0);
    for (const ObjectSpec& object : spec.objects) {
      const Eigen::Vector3d start = object.info.pose.translation();
      const Eigen::Vector3d now = world->object(object.info.name)->pose.translation();
      CAPTURE(object.info.name);
      CHECK((now - start).norm() < 2e-3);
    }
    // And the cube has not tipped.
    const Eigen::Matrix3d R = world->object("cube")->pose.linear();
    CHECK((R * Eigen::Vector3d::UnitZ()).z() > 0.9999);
  }

  TEST_CASE("a dropped object lands on the table instead of falling through") {
    const WorldSpec spec = relact::test::parseWorld(R"(
objects:
  - { name: table, shape: box,    size: [1.2, 0.8, 0.05], pos: [0.5, 0, 0.0], fixed: true }
  - { name: ball,  shape: sphere, radius: 0.03, pos: [0.5, 0.1, 0.3] }
  - { name: brick, shape: box,    size: [0.1, 0.06, 0.04], pos: [0.2, 0, 0.4], rpy: [0.3, 0.2, 0] }
)");
    auto world = SimWorld::create(spec);
    world->advanceTo(3.0);
    CHECK(world->object("ball")->pose.translation().z() == doctest::Approx(0.055).epsilon(0.02));
    const double brickZ = world->object("brick")->pose.translation().z();
    CHECK(brickZ > 0.025);
    CHECK(brickZ < 0.025 + 0.06);
    bool ballOnTable = false;
    for (const ContactInfo& c : world->contacts())
      ballOnTable |= c.bodyA == "ball" && c.bodyB == "table";
    CHECK(ballOnTable);
  }

  TEST_CASE("moveObject moves fixed and free objects; an unknown name is an error") {
    const WorldSpec spec = relact::test::parseWorld(R"(
objects:
  - { name: table,    shape: box,    size: [1.2, 0.8, 0.05], pos: [0.5, 0, 0.0], fixed: true }
  - { name: obstacle, shape: box,    size: [0.05, 0.3, 0.3], pos: [0.5, 0, 0.175], fixed: true }
  - { name: objA,     shape: sphere, radius: 0.03, pos: [0.55, 0.25, 0.055] }
)");
    auto world = SimWorld::create(spec);
    world->advanceTo(0.1);
    world->moveObject("obstacle", Eigen::Vector3d(0.5, 0.1, 0.175));
    CHECK(world->object("obstacle")->pose.translation().y() == doctest::Approx(0.1));
    world->moveObject("objA", Eigen::Vector3d(0.2, -0.2, 0.055));
    world->advanceTo(1.0);
    CHECK((world->object("objA")->pose.translation() - Eigen::Vector3d(0.2, -0.2, 0.055)).norm() <
          2e-3);
    CHECK_THROWS_WITH_AS(world->moveObject("nothing", Eigen::Vector3d::Zero()),
                         doctest::Contains("no object named 'nothing'"), std::invalid_argument);
  }
}
