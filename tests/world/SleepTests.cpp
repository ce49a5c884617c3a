// Sleeping of resting free objects: a resting tower falls asleep and stays exactly where it is,
// and what should wake it does - the arm sweeping into a block, a falling block, a scripted move
// of a block or of a fixed object - after which the woken blocks move again.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

#include "WorldTestUtil.h"

using namespace relact;
using namespace relact::internal;
using relact::test::box;

namespace {

constexpr double kEdge = 0.05;

/// A table and a tower of `count` 5 cm blocks b0 (bottom) ... at (x, y), 0.5 mm apart.
WorldSpec towerOnTable(int count, double x = 0.0, double y = 0.0) {
  WorldSpec spec;
  spec.objects.push_back(box("table", {0.8, 0.8, 0.05}, {x, y, 0}, true));
  for (int i = 0; i < count; ++i)
    spec.objects.push_back(box("b" + std::to_string(i), Eigen::Vector3d::Constant(kEdge),
                               {x, y, 0.025 + 0.0255 + i * 0.0505}, false));
  return spec;
}

bool asleep(const SimWorld& world, const std::string& name) {
  const std::vector<std::string> names = world.sleepingObjects();
  return std::find(names.begin(), names.end(), name) != names.end();
}

Eigen::Vector3d position(const SimWorld& world, const std::string& name) {
  return world.object(name)->pose.translation();
}

}  // namespace

TEST_SUITE("world.sleep") {
  TEST_CASE("a resting tower falls asleep and stays exactly where it is, its contacts reported") {
    auto world = SimWorld::create(towerOnTable(4));
    world->advanceTo(1.0);
    CHECK(world->sleepingObjects().size() == 4);
    const std::vector<ObjectInfo> before = world->objects();
    const std::vector<ContactInfo> contactsBefore = world->contacts();
    world->advanceTo(3.0);
    for (const ObjectInfo& o : before) {
      CAPTURE(o.name);
      CHECK((position(*world, o.name) - o.pose.translation()).norm() == 0.0);
    }
    // Readers see the same contacts as before it slept: each block on the one below.
    CHECK(world->contacts().size() == contactsBefore.size());
    for (int level = 1; level < 4; ++level) {
      const std::string below = "b" + std::to_string(level - 1),
                        above = "b" + std::to_string(level);
      bool touching = false;
      for (const ContactInfo& c : world->contacts())
        touching |=
            (c.bodyA == below && c.bodyB == above) || (c.bodyA == above && c.bodyB == below);
      CHECK_MESSAGE(touching, above << " on " << below);
    }
  }

  TEST_CASE("simulation.sleep: false keeps every object awake") {
    WorldSpec spec = towerOnTable(2);
    spec.simulation.sleep = test::parseWorld("simulation: { sleep: false }").simulation.sleep;
    CHECK_FALSE(spec.simulation.sleep);
    auto world = SimWorld::create(spec);
    world->advanceTo(2.0);
    CHECK(world->sleepingObjects().empty());
    CHECK(test::parseWorld("simulation: { step: 0.001 }").simulation.sleep);  // on by default
  }

  TEST_CASE("a falling block wakes the sleeping block it lands on") {
    WorldSpec spec = towerOnTable(3);
    spec.objects.push_back(
        box("dropped", Eigen::Vector3d::Constant(kEdge), {0.3, 0, 0.0505}, false));
    auto world = SimWorld::create(spec);
    world->advanceTo(1.0);
    REQUIRE(asleep(*world, "b2"));
    const Eigen::Vector3d top = position(*world, "b2");
    // Released at rest 5 cm above the tower: it lands after 0.1 s at 1 m/s.
    world->moveObject("dropped", top + Eigen::Vector3d(0, 0, kEdge + 0.05));
    bool woke = false;
    for (int k = 1; k <= 30 && !woke; ++k) {
      world->advanceTo(1.0 + 0.005 * k);
      woke = !asleep(*world, "b2");
    }
    CHECK(woke);
    // The impact moves it, and the stack of four comes to rest (and sleeps) again.
    world->advanceTo(3.0);
    CHECK((position(*world, "dropped") - top).head<2>().norm() < 0.005);
    CHECK(position(*world, "dropped").z() > top.z() + 0.04);
    CHECK(world->sleepingObjects().size() == 4);
  }

  TEST_CASE("moving a sleeping block wakes it and what rests on it: the tower above falls") {
    auto world = SimWorld::create(towerOnTable(3));
    world->advanceTo(1.0);
    REQUIRE(world->sleepingObjects().size() == 3);
    const Eigen::Vector3d middle = position(*world, "b1");
    // The bottom block is taken out sideways (a scripted event): b1 and b2 lose their support.
    world->moveObject("b0", position(*world, "b0") + Eigen::Vector3d(0.2, 0, 0));
    CHECK(world->sleepingObjects().empty());
    world->advanceTo(1.5);
    CHECK(position(*world, "b1").z() < middle.z() - 0.03);  // fell onto the table
  }

  TEST_CASE("a fixed object moved into a sleeping block wakes it and pushes it") {
    WorldSpec spec = towerOnTable(1);
    spec.objects.push_back(box("pusher", {0.05, 0.2, 0.05}, {-0.3, 0, 0.0505}, true));
    auto world = SimWorld::create(spec);
    world->advanceTo(1.0);
    REQUIRE(asleep(*world, "b0"));
    const Eigen::Vector3d start = position(*world, "b0");
    // Moved to overlap the block by 5 mm from the -x side: the contact pushes it along +x.
    world->moveObject("pusher", Eigen::Vector3d(-kEdge + 0.005, 0, 0.0505));
    CHECK_FALSE(asleep(*world, "b0"));
    world->advanceTo(1.3);
    CHECK(position(*world, "b0").x() > start.x() + 0.002);
  }

  TEST_CASE("the arm sweeping into a sleeping block wakes it and knocks it away") {
    WorldSpec spec;
    spec.robot = RobotSpec{};
    spec.robot->urdfPath = test::robotPath("arm7.urdf");
    // Leaning over at 1.2 rad in joint 2; joint 1 turns it about the vertical axis.
    Eigen::VectorXd hit(7);
    hit << 0, 1.2, 0, 0, 0, 0, 0;
    Eigen::VectorXd away = hit;
    away[0] = -1.0;
    spec.robot->q0 = away;
    // The block sits on a small fixed shelf where link7's origin is at `hit`.
    auto probe = SimWorld::create(spec);
    const KinematicModel& model = probe->robot()->model();
    KinematicData data = model.createData();
    model.forwardKinematics(hit, data);
    const Eigen::Vector3d target = model.framePose(data, model.frameId("link7")).translation();
    spec.objects.push_back(
        box("shelf", {0.1, 0.1, 0.02}, target - Eigen::Vector3d(0, 0, 0.036), true));
    spec.objects.push_back(box("block", Eigen::Vector3d::Constant(kEdge), target, false));
    auto world = SimWorld::create(spec);
    world->advanceTo(1.0);
    REQUIRE(asleep(*world, "block"));
    const Eigen::Vector3d start = position(*world, "block");
    bool woke = false;
    for (int tick = 1; tick <= 150; ++tick) {  // joint 1 from -1 to +0.5 rad in 1.5 s
      Eigen::VectorXd q = away;
      q[0] = -1.0 + 0.01 * tick;
      world->robot()->setReference(q, Eigen::VectorXd());
      world->advanceTo(1.0 + 0.01 * tick);
      woke |= !asleep(*world, "block");
    }
    CHECK(woke);
    CHECK((position(*world, "block") - start).norm() > 0.02);
  }
}
