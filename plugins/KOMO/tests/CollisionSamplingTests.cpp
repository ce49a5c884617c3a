// Collisions are checked between waypoints too (komo/StepCollisions.h): the executor moves the
// joints linearly from one waypoint to the next, and with few waypoints a body could jump
// through a thin wall between two of them. On the hand-built 7-DOF arm of
// tests/kinematics/TestArms.h, with T = 4 (a step moves the hand about 25 cm).
#include <doctest/doctest.h>

#include "TestArms.h"
#include "komo/Solver.h"
#include "komo/StepCollisions.h"

using namespace relact;
using namespace relact::komo;

namespace {

/// Smallest distance of any body to `object` along the plan as executed: 40 samples per step
/// of the linear interpolation.
double closestAlongPlan(const KinematicModel& m, const Eigen::MatrixXd& plan,
                        const ObjectInfo& object) {
  KinematicData d = m.createData();
  Eigen::VectorXd g(m.dof());
  double closest = HUGE_VAL;
  for (int t = 1; t < plan.cols(); ++t)
    for (int k = 0; k <= 40; ++k) {
      m.forwardKinematics(plan.col(t - 1) + (k / 40.0) * (plan.col(t) - plan.col(t - 1)), d);
      for (int b = 0; b < static_cast<int>(m.collisionBodies().size()); ++b)
        closest = std::min(closest, m.distance(d, b, object, g));
    }
  return closest;
}

}  // namespace

TEST_CASE("no plan passes through a 1 cm wall between two waypoints") {
  const KinematicModel m = testarms::arm7();
  Eigen::VectorXd q0(7);
  q0 << 0, -0.4, 0, -2.0, 0, 1.6, 0.8;
  std::vector<ObjectInfo> scene = testarms::referenceScene();
  // Where link7 is at t = 1 s and t = 2 s of the plan without the obstacle: a 16 x 16 cm wall,
  // 1 cm thick, across that move, halfway.
  const Eigen::Vector3d before(0.387, 0.051, 0.593), after(0.536, 0.157, 0.407);
  ObjectInfo& wall = scene[2];
  wall.name = "wall";
  wall.shape.size = Eigen::Vector3d(0.01, 0.16, 0.16);
  wall.pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitX(), after - before)
                           .toRotationMatrix();
  wall.pose.translation() = (before + after) / 2;
  Specs specs = loadSpecs(std::string(KOMO_CONFIG_DIR) + "/reach_objA.yaml");
  specs.T = 4;
  specs.collision->objects = {"table", "wall"};

  const Problem problem(specs, m, q0, scene);
  const Result r = solve(problem, specs.solver);
  INFO(statusName(r.status) << ": " << rejectionReason(problem, specs.solver, r));
  REQUIRE(rejectionReason(problem, specs.solver, r).empty());
  // The margin (3 cm) holds along the executed motion, not only at the waypoints.
  CHECK(closestAlongPlan(m, r.trajectory, wall) >= 0.03 - 2e-3);

  // Checked only at the waypoints (one sample per step), the same problem's plan goes through.
  Problem waypointsOnly = problem;
  waypointsOnly.sampleSpacing = HUGE_VAL;
  const Result through = solve(waypointsOnly, specs.solver);
  REQUIRE(rejectionReason(waypointsOnly, specs.solver, through).empty());
  CHECK(closestAlongPlan(m, through.trajectory, wall) < 0);
}

TEST_CASE("the samples per step follow how far the bodies can move") {
  const KinematicModel m = testarms::arm7();
  const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(7);
  Specs specs = loadSpecs(std::string(KOMO_CONFIG_DIR) + "/reach_objA.yaml");
  const Problem p(specs, m, q0, testarms::referenceScene());
  CHECK(p.sampleSpacing == doctest::Approx(0.05));  // link7's radius, the smallest
  const StepCollisions collisions(p);
  Eigen::VectorXd to = q0;
  CHECK(collisions.samples(q0, to) == 1);
  to[6] = 0.01;  // joint 7 turns the hand's capsule, 4.5 cm long, about its own axis
  CHECK(collisions.samples(q0, to) == 1);
  to[0] = 0.5;  // joint 1 swings the whole arm (about 1.1 m from it to the hand's end)
  const int samples = collisions.samples(q0, to);
  CHECK(samples >= 10);  // 0.5 rad x 1.1 m / 5 cm
  CHECK(samples <= StepCollisions::kMaxSamples);
}
