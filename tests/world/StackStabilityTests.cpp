// Bigger worlds: a single tower of ten free blocks on a table beside the swaying arm stays
// where it was put for ten simulated seconds, and the way free objects are mobilized
// (Translation + Ball) moves a tumbling block exactly as Simbody's one Free mobilizer does.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "WorldTestUtil.h"

using namespace relact;
using namespace relact::internal;
using relact::test::box;

namespace {

constexpr double kEdge = 0.05;  // m, the blocks of configs/world/blocks.yaml
constexpr double kGap = 0.0005;

/// arm7 beside a table with `count` 5 cm blocks of 0.1 kg stacked in one tower, 0.5 mm apart.
WorldSpec towerWorld(int count) {
  WorldSpec spec;
  spec.robot = RobotSpec{};
  spec.robot->urdfPath = test::robotPath("arm7.urdf");
  spec.robot->q0 = (Eigen::VectorXd(7) << 0, 0.5, 0, -1.2, 0, 0.9, 0).finished();
  spec.objects.push_back(box("table", {0.8, 0.8, 0.05}, {0.7, 0, 0}, true, 0));
  for (int i = 0; i < count; ++i)
    spec.objects.push_back(box("b" + std::to_string(i), Eigen::Vector3d::Constant(kEdge),
                               {0.55, 0.2, 0.025 + (kEdge / 2 + kGap) + i * (kEdge + kGap)}, false,
                               0.1));
  return spec;
}

double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle();
}

}  // namespace

TEST_SUITE("world.stack") {
  TEST_CASE("a tower of ten blocks stands for ten seconds while the arm moves beside it") {
    // Awake all the time (the contact itself holds the tower), and with sleeping as shipped.
    bool sleep = false;
    SUBCASE("sleeping off") {
      sleep = false;
    }
    SUBCASE("sleeping on") {
      sleep = true;
    }
    CAPTURE(sleep);
    WorldSpec spec = towerWorld(10);
    spec.simulation.sleep = sleep;
    auto world = SimWorld::create(spec);
    std::vector<ObjectInfo> start;
    for (const ObjectInfo& o : world->objects())
      if (!o.fixed) start.push_back(o);
    REQUIRE(start.size() == 10);
    const Eigen::VectorXd home = world->robot()->state().q;
    // The arm sways (away from the tower) at the kernel's 100 Hz, shaking the table's world.
    for (int tick = 1; tick <= 1000; ++tick) {
      const double t = 0.01 * tick;
      world->robot()->setReference(
          home + Eigen::VectorXd::Constant(7, 0.3 * std::sin(2 * M_PI * 0.25 * t)),
          Eigen::VectorXd());
      world->advanceTo(t);
    }
    REQUIRE(world->time() == doctest::Approx(10.0));
    for (std::size_t i = 0; i < start.size(); ++i) {
      CAPTURE(start[i].name);
      const ObjectInfo after = *world->object(start[i].name);
      const Eigen::Vector3d moved = after.pose.translation() - start[i].pose.translation();
      // Not drifted off the tower: a tenth of the block's edge would be the start of a topple.
      CHECK(moved.head<2>().norm() < 0.002);
      CHECK(angleBetween(start[i].pose.linear(), after.pose.linear()) < 0.02);  // rad
      // Settled onto what is below, never risen; the penalty contact gives about 0.25 mm per
      // block of weight it carries (docs/world.md), 2.2 mm under the nine above the bottom one.
      CHECK(moved.z() < 0);
      const double below =
          i == 0 ? 0.025 : world->object(start[i - 1].name)->pose.translation().z() + kEdge / 2;
      const double penetration = below - (after.pose.translation().z() - kEdge / 2);
      CHECK(penetration > 0);
      CHECK(penetration < 0.0003 * static_cast<double>(start.size() - i) + 0.0002);
    }
    // And at rest: the last second moved nothing by more than half a millimetre.
    const std::vector<ObjectInfo> settled = world->objects();
    world->advanceTo(11.0);
    for (const ObjectInfo& o : settled)
      CHECK((world->object(o.name)->pose.translation() - o.pose.translation()).norm() < 5e-4);
    CHECK(world->sleepingObjects().size() == (sleep ? 10u : 0u));
  }

  TEST_CASE("a tumbling block moves on Translation + Ball as on Simbody's Free mobilizer") {
    // Thrown upwards and spinning about all three axes (no contact: it stays in the air for
    // the 0.4 s compared), the brick's path is the rigid body's - gyroscopic terms included -
    // whichever way it is mobilized.
    auto pathWith = [](FreeObjectMobilizer mobilizer) {
      WorldSpec spec;
      spec.floor = false;
      spec.simulation.freeObjectMobilizer = mobilizer;
      spec.simulation.sleep = false;  // thrown and in the air anyway
      ObjectSpec block = box("brick", {0.2, 0.1, 0.05}, {0, 0, 1}, false, 1.5);
      block.info.pose.linear() =
          Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
      spec.objects.push_back(block);
      auto world = SimWorld::create(spec);
      world->setObjectVelocity("brick", {6, -4, 9}, {0.3, 0.2, 2.0});
      std::vector<Eigen::Isometry3d> path;
      for (int k = 1; k <= 40; ++k) {
        world->advanceTo(0.01 * k);
        path.push_back(world->object("brick")->pose);
      }
      return path;
    };
    const auto split = pathWith(FreeObjectMobilizer::TranslationAndBall);
    const auto free = pathWith(FreeObjectMobilizer::Free);
    REQUIRE(split.size() == free.size());
    for (std::size_t k = 0; k < split.size(); ++k) {
      CAPTURE(k);
      CHECK((split[k].translation() - free[k].translation()).norm() < 1e-9);
      CHECK(angleBetween(split[k].linear(), free[k].linear()) < 1e-9);
    }
    // The centre flies the parabola (semi-explicit Euler: within its first-order error).
    const Eigen::Vector3d expected(0.3 * 0.4, 0.2 * 0.4, 1 + 2.0 * 0.4 - 9.81 * 0.16 / 2);
    CHECK((split.back().translation() - expected).norm() < 0.005);
    // It did spin: the comparison above is not one of two resting bricks.
    CHECK(angleBetween(split.front().linear(), split.back().linear()) > 1.0);
  }

  TEST_CASE("setObjectVelocity names the API and the object it cannot move") {
    WorldSpec spec = towerWorld(1);
    spec.robot.reset();
    auto world = SimWorld::create(spec);
    CHECK_THROWS_WITH_AS(world->setObjectVelocity("table", {0, 0, 0}, {1, 0, 0}),
                         "SimWorld::setObjectVelocity: object 'table' is fixed and cannot move",
                         std::invalid_argument);
    CHECK_THROWS_WITH_AS(world->setObjectVelocity("nothing", {0, 0, 0}, {1, 0, 0}),
                         "SimWorld::setObjectVelocity: no object named 'nothing' in the world "
                         "(objects: table, b0)",
                         std::invalid_argument);
  }
}
