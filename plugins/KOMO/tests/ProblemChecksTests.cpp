// What komo_core says about a problem before iterating (komo/ProblemChecks.h,
// komo/CollisionPairs.h), on the hand-built 7-DOF arm of tests/kinematics/TestArms.h: pairs no
// motion can separate are left out and named, a start in collision is named with its depth at
// once, targets inside fixed objects and frames inside their own link are warned about.
#include <doctest/doctest.h>

#include <random>

#include "TestArms.h"
#include "komo/ProblemChecks.h"
#include "komo/Solver.h"

using namespace relact;
using namespace relact::komo;

namespace {

Eigen::VectorXd armStart() {
  Eigen::VectorXd q0(7);
  q0 << 0, -0.4, 0, -2.0, 0, 1.6, 0.8;
  return q0;
}

ObjectInfo box(const std::string& name, Eigen::Vector3d size, Eigen::Vector3d pos) {
  ObjectInfo o;
  o.name = name;
  o.shape.type = ShapeType::Box;
  o.shape.size = size;
  o.pose.translation() = pos;
  return o;
}

/// The reference reach (5 cm above objA) with a collision margin and these objects.
Specs reachSpecs(double margin, std::vector<std::string> objects) {
  Specs s = parseSpecs(R"(
T: 50
duration: 4.0
objectives:
  - { type: reach, frame: endeff, target: objA, offset: [0, 0, 0.05] }
  - { type: rest }
constraints:
  - { type: joint_limits, margin: 0.02 }
)",
                       "reach.yaml");
  s.collision = CollisionConstraint{margin, std::move(objects), 0};
  return s;
}

bool anyContains(const std::vector<std::string>& lines, const std::string& a,
                 const std::string& b = "") {
  for (const std::string& l : lines)
    if (l.find(a) != std::string::npos && l.find(b) != std::string::npos) return true;
  return false;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

}  // namespace

TEST_CASE("motionBound bounds how far a body moves over random configurations") {
  const KinematicModel m = testarms::arm7();
  KinematicData start = m.createData(), moved = m.createData();
  const Eigen::VectorXd q0 = armStart();
  m.forwardKinematics(q0, start);
  std::mt19937 rng(5);
  for (int b = 0; b < static_cast<int>(m.collisionBodies().size()); ++b) {
    const CollisionBody& c = m.collisionBodies()[b];
    const double bound = motionBound(m, start, b, true);
    double largest = 0;
    for (int i = 0; i < 300; ++i) {
      m.forwardKinematics(testarms::randomConfiguration(m, rng), moved);
      for (const Eigen::Vector3d& p : {c.a, c.b})
        largest =
            std::max(largest, (moved.linkPose[c.link] * p - start.linkPose[c.link] * p).norm());
    }
    INFO("body " << b << ": moved " << largest << ", bound " << bound);
    CHECK(largest <= bound + 1e-12);
    CHECK(motionBound(m, start, b, false) >= bound);  // free joints reach at least as far
  }
  // link1's capsule lies on joint 1's axis, the only joint that moves it: nothing moves it.
  CHECK(motionBound(m, start, 0, true) < 1e-12);
  // The hand is moved by all seven joints: far.
  CHECK(motionBound(m, start, 6, true) > 0.5);
}

TEST_CASE("a pair no motion can separate is left out and named; the plan then converges") {
  const KinematicModel m = testarms::arm7();
  // A desk under the base whose top (z = 0.07) is 1.75 cm below link1's capsule: link1 only
  // turns about its own axis, so it can never get the 3 cm margin.
  std::vector<ObjectInfo> scene = testarms::referenceScene();
  scene[0] = box("desk", {0.8, 0.8, 0.05}, {0.2, 0, 0.045});
  scene[1].pose.translation().z() = 0.1;  // objA on the desk
  const Specs specs = reachSpecs(0.03, {"desk", "obstacle"});
  Problem p(specs, m, armStart(), scene);
  REQUIRE(p.unmovable.size() == 1);
  CHECK(m.linkNames()[m.collisionBodies()[p.unmovable[0].pair.body].link] == "link1");
  CHECK(p.obstacles[p.unmovable[0].pair.object].name == "desk");
  CHECK(p.unmovable[0].distance == doctest::Approx(0.0175).epsilon(1e-6));
  CHECK(p.pairs.size() == 2 * 7 - 1);

  const std::vector<std::string> warnings = problemWarnings(p, scene);
  INFO(joined(warnings));
  REQUIRE(warnings.size() == 1);
  CHECK(anyContains(warnings, "'link1' is 0.017 m from 'desk'", "left out"));
  CHECK(anyContains(warnings, "margin 0.030 m"));

  const Result r = solve(p, specs.solver);
  INFO(statusName(r.status) << ": " << r.message);
  CHECK(rejectionReason(p, specs.solver, r).empty());

  // Held anyway, the pair is what makes the plan fail: the regression the check removes.
  Problem held = p;
  held.pairs.push_back(p.unmovable[0].pair);
  held.unmovable.clear();
  const Result stuck = solve(held, specs.solver);
  CHECK(rejectionReason(held, specs.solver, stuck).find("no feasible solution") !=
        std::string::npos);
}

TEST_CASE("a start in collision is named (link, object, depth) without iterating") {
  const KinematicModel m = testarms::arm7();
  std::vector<ObjectInfo> scene = testarms::referenceScene();
  // link5's capsule runs from (0.021, 0, 0.741) to (0.236, 0, 0.735), radius 0.06: its top is
  // about 3 cm into the post's bottom face at z = 0.77.
  scene.push_back(box("post", {0.1, 0.1, 0.1}, {0.13, 0, 0.82}));
  const Specs specs = reachSpecs(0.03, {"obstacle", "post"});
  const Problem p(specs, m, armStart(), scene);
  int iterations = 0;
  const Result r = solve(p, specs.solver, [&](const IterationLog&) { ++iterations; });
  CHECK(r.status == Status::InfeasibleStart);
  CHECK(r.iterations == 0);
  CHECK(iterations == 0);
  const std::string why = rejectionReason(p, specs.solver, r);
  INFO(why);
  CHECK(why.find("the start configuration is in collision: 'link5' is 0.0") == 0);
  CHECK(why.find("inside 'post'") != std::string::npos);
  // The depth agrees with the kinematics.
  KinematicData d = m.createData();
  m.forwardKinematics(armStart(), d);
  Eigen::VectorXd g(7);
  char depth[16];
  std::snprintf(depth, sizeof depth, "%.3f m", -m.distance(d, 4, scene.back(), g));
  CHECK(why.find(depth) != std::string::npos);

  // Raised until it only touches (0.5 mm deep, within the 1 mm tolerance): no collision.
  std::vector<ObjectInfo> touching = scene;
  double deepest = 0;
  for (int b = 0; b < 7; ++b) deepest = std::min(deepest, m.distance(d, b, scene.back(), g));
  touching.back().pose.translation().z() += -deepest - 0.0005;
  double closest = 1;
  for (int b = 0; b < 7; ++b) closest = std::min(closest, m.distance(d, b, touching.back(), g));
  REQUIRE(closest < 0);
  REQUIRE(closest > -1e-3);
  const Problem q(specs, m, armStart(), touching);
  CHECK(startCollision(q, 1e-3).empty());
}

TEST_CASE("warnings: a target inside a fixed object, a frame inside its own link") {
  KinematicModel m = testarms::arm7();
  const std::vector<ObjectInfo> scene = testarms::referenceScene();
  Specs specs = reachSpecs(0.03, {"table", "obstacle"});

  SUBCASE("the reference reach: no warning") {
    const Problem p(specs, m, armStart(), scene);
    CHECK(problemWarnings(p, scene).empty());
  }
  SUBCASE("the target at the centre of the fixed obstacle") {
    specs.reach[0].targetObject = "obstacle";
    specs.reach[0].offset.setZero();
    const Problem p(specs, m, armStart(), scene);
    const auto warnings = problemWarnings(p, scene);
    INFO(joined(warnings));
    CHECK(anyContains(warnings, "target of reach endeff -> obstacle (0.500, 0.000, 0.175)",
                      "0.025 m inside the fixed object 'obstacle'"));
  }
  SUBCASE("a target point in the table; objA itself is not fixed, so inside it is no warning") {
    specs.reach[0].targetObject.clear();
    specs.reach[0].targetPoint = Eigen::Vector3d(0.6, -0.2, 0.01);
    specs.reach[0].offset.setZero();
    Problem p(specs, m, armStart(), scene);
    CHECK(anyContains(problemWarnings(p, scene), "0.015 m inside the fixed object 'table'"));
    specs.reach[0].targetPoint = scene[1].pose.translation();
    Problem atObjA(specs, m, armStart(), scene);
    CHECK(problemWarnings(atObjA, scene).empty());
  }
  SUBCASE("a frame 2 cm along link7, inside its capsule (radius 5 cm)") {
    Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
    offset.translation() = Eigen::Vector3d(0, 0, 0.02);
    m.addFrame("palm", 7, offset);
    specs.reach[0].frame = "palm";
    const Problem p(specs, m, armStart(), scene);
    CHECK(anyContains(problemWarnings(p, scene),
                      "frame 'palm' lies 0.050 m inside the collision body of its own link "
                      "'link7'"));
  }
}
