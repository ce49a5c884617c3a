// The floor: a ground plane at z = 0 with contact, on by default, `world.floor: false` removes it.
#include <doctest/doctest.h>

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
