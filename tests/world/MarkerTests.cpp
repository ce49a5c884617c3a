// Markers: objects with `collide: false` are in the world (objects(), poses, facts) but nothing
// touches them: no contact force, no contact reported.
#include <doctest/doctest.h>

#include "WorldTestUtil.h"

using namespace relact;
using namespace relact::internal;

namespace {

/// planar2 swings its horizontal arm down through the place of a fixed box (as in
/// world.contact's first case), and a free sphere starts resting on the box.
std::string planarThroughBox(const std::string& collide) {
  return "floor: false\nrobot:\n  urdf: " + relact::test::robotPath("planar2.urdf") +
         "\n  q0: [0, 0]\nobjects:\n"
         "  - { name: block, shape: box, size: [0.3, 0.4, 0.2], pos: [0.7, 0, -0.15], "
         "fixed: true" + collide + " }\n";
}

}  // namespace

TEST_SUITE("world.contact") {
  TEST_CASE("a fixed marker (collide: false) neither stops the arm nor is reported") {
    auto world = SimWorld::create(relact::test::parseWorld(planarThroughBox(", collide: false")));
    REQUIRE(world->object("block").has_value());
    CHECK_FALSE(world->object("block")->collide);
    Robot& robot = *world->robot();
    robot.setReference(Eigen::Vector2d(0.8, 0.0), Eigen::VectorXd());
    for (int i = 1; i <= 20; ++i) {
      world->advanceTo(0.1 * i);
      for (const ContactInfo& c : world->contacts()) CHECK(c.bodyB != "block");
    }
    CHECK(robot.state().q[0] == doctest::Approx(0.8).epsilon(1e-3));  // went through
    // The same box colliding stops it (world.contact's first case): the key is what differs.
    auto solid = SimWorld::create(relact::test::parseWorld(planarThroughBox(", collide: true")));
    CHECK(solid->object("block")->collide);
    solid->robot()->setReference(Eigen::Vector2d(0.8, 0.0), Eigen::VectorXd());
    solid->advanceTo(2.0);
    CHECK(solid->robot()->state().q[0] < 0.4);
  }

  TEST_CASE("a free object does not rest on a marker, and a marker does not rest on anything") {
    const std::string yaml = R"(
objects:
  - { name: table, shape: box, size: [0.6, 0.6, 0.4], pos: [0, 0, 0.2], fixed: true, collide: false }
  - { name: cube,  shape: box, size: [0.1, 0.1, 0.1], pos: [0, 0, 0.45], mass: 0.5 }
  - { name: ghost, shape: sphere, radius: 0.05, pos: [1, 0, 0.5], collide: false }
)";
    auto world = SimWorld::create(relact::test::parseWorld(yaml));
    world->advanceTo(1.0);
    CHECK(world->object("cube")->pose.translation().z() == doctest::Approx(0.05).epsilon(0.2));
    CHECK(world->object("ghost")->pose.translation().z() < -3);  // fell through the floor
    for (const ContactInfo& c : world->contacts()) {
      CHECK(c.bodyA != "ghost");
      CHECK(c.bodyB != "table");
    }
  }

  TEST_CASE("collide must be a boolean") {
    CHECK_THROWS_WITH(relact::test::parseWorld(
                          "objects:\n  - { name: m, shape: sphere, radius: 0.1, collide: 2 }"),
                      doctest::Contains("collide"));
  }
}
