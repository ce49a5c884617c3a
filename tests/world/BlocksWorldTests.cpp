// Bigger worlds: the shipped blocks world (configs/world/blocks.yaml, twelve free blocks in
// three towers on a table, the arm beside them) stays stacked under the world's contact.
#include <doctest/doctest.h>
#include <yaml-cpp/yaml.h>

#include "WorldTestUtil.h"

using namespace relact;
using namespace relact::internal;

TEST_SUITE("world.blocks") {
  TEST_CASE("twelve stacked blocks stay stacked, upright and at rest for three seconds") {
    const std::string file = std::string(RELACT_ROBOTS_DIR) + "/../world/blocks.yaml";
    const WorldSpec spec = parseWorldSpec(YAML::LoadFile(file)["world"], file);
    auto world = SimWorld::create(spec);
    for (const std::string& w : world->warnings()) MESSAGE(w);
    std::vector<ObjectInfo> start;
    for (const ObjectInfo& o : world->objects())
      if (!o.fixed) start.push_back(o);
    REQUIRE(start.size() >= 10);
    world->advanceTo(3.0);
    for (const ObjectInfo& before : start) {
      CAPTURE(before.name);
      const ObjectInfo after = *world->object(before.name);
      const Eigen::Vector3d moved = after.pose.translation() - before.pose.translation();
      CHECK(moved.head<2>().norm() < 0.003);  // still on the tower
      // Settled onto the block below: by the 0.5 mm gaps beneath it and the contact's give
      // (below 0.7 mm a contact under the tower's weight).
      const int level = std::stoi(before.name.substr(1)) % 4;
      CHECK(moved.z() < 0);
      CHECK(-moved.z() < 0.0012 * (level + 1));
      CHECK(after.pose.linear().col(2).z() > 0.999);  // upright: tilted by < 2.6 degrees
    }
    // At rest: another half second moves nothing by more than a millimetre.
    std::vector<ObjectInfo> settled = world->objects();
    world->advanceTo(3.5);
    for (const ObjectInfo& o : settled)
      CHECK((world->object(o.name)->pose.translation() - o.pose.translation()).norm() < 1e-3);
    // Each block rests on the one below (or the table): the contacts say so.
    for (int tower = 0; tower < 3; ++tower)
      for (int level = 1; level < 4; ++level) {
        const std::string below = "b" + std::to_string(4 * tower + level - 1);
        const std::string above = "b" + std::to_string(4 * tower + level);
        bool touching = false;
        for (const ContactInfo& c : world->contacts())
          touching |= (c.bodyA == below && c.bodyB == above) ||
                      (c.bodyA == above && c.bodyB == below);
        CHECK_MESSAGE(touching, above << " on " << below);
      }
  }
}
