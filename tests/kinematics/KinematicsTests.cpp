// Forward kinematics, Jacobians and collision distances of relact::KinematicModel.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "GeometryDistance.h"
#include "TestArms.h"

using namespace relact;
using relact::testarms::iiwa7;
using relact::testarms::planar2;
using relact::testarms::randomConfiguration;
using relact::testarms::transform;

namespace {

ObjectInfo makeObject(ShapeType type, Eigen::Vector3d size, double radius, double length,
                      const Eigen::Isometry3d& pose) {
  ObjectInfo o;
  o.name = "obj";
  o.shape.type = type;
  o.shape.size = size;
  o.shape.radius = radius;
  o.shape.length = length;
  o.pose = pose;
  return o;
}

/// A model with one free-floating point body: prismatic x, y, z joints, a sphere or capsule.
KinematicModel pointRobot(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) {
  std::vector<KinematicJoint> joints(3);
  for (int i = 0; i < 3; ++i) {
    joints[i].name = "p" + std::to_string(i);
    joints[i].type = JointType::Prismatic;
    joints[i].parentLink = i;
    joints[i].childLink = i + 1;
    joints[i].axis = Eigen::Vector3d::Unit(i);
    joints[i].lower = -10;
    joints[i].upper = 10;
  }
  return KinematicModel({"w", "x", "y", "body"}, joints, {{3, a, b, radius}},
                        Eigen::Isometry3d::Identity());
}

double distanceAt(const KinematicModel& m, KinematicData& d, const Eigen::VectorXd& q, int body,
                  const ObjectInfo& o, Eigen::VectorXd& grad) {
  m.forwardKinematics(q, d);
  return m.distance(d, body, o, grad);
}

std::vector<ObjectInfo> testObjects() {
  const Eigen::Isometry3d tilted = transform(0.45, 0.1, 0.4, 0.3, -0.2, 0.7);
  return {makeObject(ShapeType::Box, {0.2, 0.3, 0.15}, 0, 0, tilted),
          makeObject(ShapeType::Sphere, {0, 0, 0}, 0.12, 0, tilted),
          makeObject(ShapeType::Cylinder, {0, 0, 0}, 0.1, 0.3, tilted),
          makeObject(ShapeType::Capsule, {0, 0, 0}, 0.08, 0.25, tilted)};
}

}  // namespace

TEST_CASE("planar 2-link forward kinematics matches the closed form") {
  const double l1 = 0.7, l2 = 0.45;
  KinematicModel m = planar2(l1, l2);
  KinematicData d = m.createData();
  REQUIRE(m.dof() == 2);
  CHECK(m.jointNames() == std::vector<std::string>{"j1", "j2"});
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-3, 3);
  for (int k = 0; k < 50; ++k) {
    Eigen::VectorXd q(2);
    q << u(rng), u(rng);
    m.forwardKinematics(q, d);
    Eigen::Vector3d tip = m.framePose(d, m.frameId("tip")).translation();
    CHECK(tip.x() == doctest::Approx(l1 * std::cos(q[0]) + l2 * std::cos(q[0] + q[1])));
    CHECK(tip.y() == doctest::Approx(l1 * std::sin(q[0]) + l2 * std::sin(q[0] + q[1])));
    CHECK(std::abs(tip.z()) < 1e-12);
    Eigen::Matrix3d R = m.framePose(d, m.frameId("link2")).linear();
    CHECK(std::atan2(R(1, 0), R(0, 0)) == doctest::Approx(std::remainder(q[0] + q[1], 2 * M_PI)));
    Eigen::MatrixXd J(3, 2);
    m.framePositionJacobian(d, m.frameId("tip"), J);
    CHECK(J(0, 1) == doctest::Approx(-l2 * std::sin(q[0] + q[1])));
    CHECK(J(1, 0) == doctest::Approx(l1 * std::cos(q[0]) + l2 * std::cos(q[0] + q[1])));
  }
}

TEST_CASE("model construction validates the tree and orders q") {
  KinematicModel m = iiwa7();
  CHECK(m.dof() == 7);
  CHECK(m.frameId("link0") == 0);
  CHECK(m.frameId("link7") == 7);
  CHECK(m.frameId("endeff") == 8);
  CHECK(m.frameId("nope") == -1);
  CHECK(m.upperLimits()[6] == doctest::Approx(175 * M_PI / 180));
  auto joints = m.joints();
  std::swap(joints[0].parentLink, joints[0].childLink);  // child before parent
  CHECK_THROWS_AS(KinematicModel(m.linkNames(), joints, {}, Eigen::Isometry3d::Identity()),
                  std::invalid_argument);
  auto twoParents = m.joints();
  twoParents[2].childLink = 2;
  CHECK_THROWS_AS(KinematicModel(m.linkNames(), twoParents, {}, Eigen::Isometry3d::Identity()),
                  std::invalid_argument);
  CHECK_THROWS(m.addFrame("endeff", 3, Eigen::Isometry3d::Identity()));
}

TEST_CASE("point Jacobians of a 7-DOF chain match central finite differences") {
  KinematicModel m = iiwa7();
  KinematicData d = m.createData(), dh = m.createData();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  Eigen::MatrixXd J(3, 7), Jfd(3, 7);
  const double h = 1e-6;
  for (int k = 0; k < 40; ++k) {
    Eigen::VectorXd q = randomConfiguration(m, rng);
    const int link = 1 + k % 7;
    Eigen::Vector3d point(u(rng), u(rng), u(rng));
    m.forwardKinematics(q, d);
    m.pointJacobian(d, link, point, J);
    for (int i = 0; i < 7; ++i) {
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      m.forwardKinematics(qp, dh);
      Eigen::Vector3d pp = dh.linkPose[link] * point;
      m.forwardKinematics(qm, dh);
      Eigen::Vector3d pm = dh.linkPose[link] * point;
      Jfd.col(i) = (pp - pm) / (2 * h);
    }
    CHECK((J - Jfd).cwiseAbs().maxCoeff() < 1e-8);
    // Joints beyond the link do not move it.
    for (int i = link; i < 7; ++i) CHECK(J.col(i).norm() == 0.0);
  }
}

TEST_CASE("prismatic joints translate along their axis") {
  KinematicModel m = pointRobot({0, 0, 0}, {0, 0, 0}, 0.1);
  KinematicData d = m.createData();
  Eigen::VectorXd q(3);
  q << 0.3, -0.2, 1.5;
  m.forwardKinematics(q, d);
  CHECK((d.linkPose[3].translation() - q).norm() < 1e-15);
  Eigen::MatrixXd J(3, 3);
  m.pointJacobian(d, 3, Eigen::Vector3d(1, 2, 3), J);
  CHECK((J - Eigen::Matrix3d::Identity()).norm() < 1e-15);
}

TEST_CASE("signed distances of simple placements") {
  KinematicModel sphere = pointRobot({0, 0, 0}, {0, 0, 0}, 0.1);
  KinematicModel capsule = pointRobot({-0.2, 0, 0}, {0.2, 0, 0}, 0.05);  // along x
  KinematicData ds = sphere.createData(), dc = capsule.createData();
  Eigen::VectorXd g(3);
  const Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  ObjectInfo box = makeObject(ShapeType::Box, {1.0, 0.4, 0.2}, 0, 0, origin);
  ObjectInfo ball = makeObject(ShapeType::Sphere, {}, 0.3, 0, origin);
  ObjectInfo cyl = makeObject(ShapeType::Cylinder, {}, 0.2, 0.6, origin);
  ObjectInfo cap = makeObject(ShapeType::Capsule, {}, 0.2, 0.6, origin);
  auto at = [](double x, double y, double z) { return Eigen::Vector3d(x, y, z); };

  // Sphere (r 0.1) above the box's top face (z = 0.1): gap 0.5 - 0.1 - 0.1.
  CHECK(distanceAt(sphere, ds, at(0, 0, 0.5), 0, box, g) == doctest::Approx(0.3));
  CHECK((g - at(0, 0, 1)).norm() < 1e-12);
  // Near a corner: Euclidean distance to the corner.
  CHECK(distanceAt(sphere, ds, at(0.8, 0.5, 0.4), 0, box, g) ==
        doctest::Approx(std::sqrt(0.09 + 0.09 + 0.09) - 0.1));
  // Inside the box: minus the distance to the nearest face, minus the radius.
  CHECK(distanceAt(sphere, ds, at(0.1, 0, 0.05), 0, box, g) == doctest::Approx(-0.05 - 0.1));
  CHECK((g - at(0, 0, 1)).norm() < 1e-12);
  CHECK(distanceAt(sphere, ds, at(0.6, 0, 0), 0, ball, g) == doctest::Approx(0.2));
  CHECK(distanceAt(sphere, ds, at(0.5, 0, 0.1), 0, cyl, g) == doctest::Approx(0.2));
  CHECK(distanceAt(sphere, ds, at(0.5, 0, 0.7), 0, cyl, g) ==
        doctest::Approx(std::hypot(0.3, 0.4) - 0.1));
  CHECK(distanceAt(sphere, ds, at(0, 0, 0.9), 0, cap, g) == doctest::Approx(0.9 - 0.3 - 0.3));
  CHECK(distanceAt(sphere, ds, at(0.5, 0, 0.2), 0, cap, g) == doctest::Approx(0.2));

  // Capsule (half length 0.2 along x, r 0.05) beside the box: its end is closest.
  CHECK(distanceAt(capsule, dc, at(0.9, 0, 0), 0, box, g) == doctest::Approx(0.7 - 0.5 - 0.05));
  CHECK((g - at(1, 0, 0)).norm() < 1e-9);
  // Parallel above the top face: the whole segment is at the same height.
  CHECK(distanceAt(capsule, dc, at(0.1, 0, 0.3), 0, box, g) == doctest::Approx(0.15));
  // Crossing the corner edge region of a cylinder diagonally: compare with dense sampling.
  KinematicModel diag = pointRobot({-0.3, -0.3, 0}, {0.3, 0.3, 0.2}, 0.0);
  KinematicData dd = diag.createData();
  for (const ObjectInfo& o : testObjects()) {
    Eigen::Vector3d pos(0.6, -0.1, 0.5);
    double d = distanceAt(diag, dd, pos, 0, o, g);
    double sampled = 1e9;
    Eigen::VectorXd gs(3);
    KinematicModel point = pointRobot({0, 0, 0}, {0, 0, 0}, 0.0);
    KinematicData dp = point.createData();
    for (int i = 0; i <= 20000; ++i) {
      Eigen::Vector3d p = pos + at(-0.3, -0.3, 0) + (i / 20000.0) * at(0.6, 0.6, 0.2);
      sampled = std::min(sampled, distanceAt(point, dp, p, 0, o, gs));
    }
    CHECK(d <= sampled + 1e-12);
    CHECK(d == doctest::Approx(sampled).epsilon(1e-6));
  }
}

TEST_CASE("distance gradients of the 7-DOF arm match finite differences") {
  KinematicModel m = iiwa7();
  KinematicData d = m.createData();
  std::mt19937 rng(11);
  Eigen::VectorXd g(7), gp(7), gm(7);
  const double h = 1e-7;
  int checked = 0;
  for (const ObjectInfo& o : testObjects()) {
    for (int k = 0; k < 60; ++k) {
      Eigen::VectorXd q = randomConfiguration(m, rng);
      const int body = k % 7;
      const double d0 = distanceAt(m, d, q, body, o, g);
      Eigen::VectorXd fd(7), left(7), right(7);
      for (int i = 0; i < 7; ++i) {
        Eigen::VectorXd qp = q, qm = q;
        qp[i] += h;
        qm[i] -= h;
        const double dp = distanceAt(m, d, qp, body, o, gp);
        const double dm = distanceAt(m, d, qm, body, o, gm);
        fd[i] = (dp - dm) / (2 * h);
        right[i] = (dp - d0) / h;
        left[i] = (d0 - dm) / h;
        CHECK(std::abs(dp - d0) <= 2.0 * h + 1e-12);  // continuous: bounded by arm reach
      }
      // Only compare where the distance is smooth (one-sided slopes agree).
      if ((left - right).cwiseAbs().maxCoeff() > 1e-4) continue;
      ++checked;
      CHECK((g - fd).cwiseAbs().maxCoeff() < 1e-5);
    }
  }
  CHECK(checked > 200);
}

TEST_CASE("segment distances to every shape match dense sampling, crossing ones included") {
  // Random segments about the tilted shapes: outside, touching corners and edges, and passing
  // through them (negative distances). The segment's smallest distance is no more than any
  // sample's and within the sampling error of the best one.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coordinate(-0.35, 0.35);
  int crossing = 0;
  for (const ObjectInfo& o : testObjects()) {
    for (int k = 0; k < 300; ++k) {
      const Eigen::Vector3d centre = o.pose.translation();
      const Eigen::Vector3d a =
          centre + Eigen::Vector3d(coordinate(rng), coordinate(rng), coordinate(rng));
      // Every tenth a point, every tenth an end inside the shape (a capsule's tip in a box).
      const Eigen::Vector3d offset(coordinate(rng), coordinate(rng), coordinate(rng));
      Eigen::Vector3d b = centre + offset;
      if (k % 10 == 0) b = a;
      if (k % 10 == 5) b = centre + 0.01 * offset;
      const geometry::SegmentDistance s = geometry::segmentToShape(a, b, o.shape, o.pose);
      double sampled = HUGE_VAL;
      const int samples = 4000;
      for (int i = 0; i <= samples; ++i)
        sampled = std::min(sampled,
                           geometry::pointToShape(a + (i / double(samples)) * (b - a), o.shape,
                                                  o.pose)
                               .distance);
      const geometry::PointDistance at = geometry::pointToShape(a + s.t * (b - a), o.shape, o.pose);
      CHECK(s.distance == doctest::Approx(at.distance).epsilon(1e-12));  // the point it names
      // Inside, the closest point of a box is where two faces tie: either normal is right.
      if (s.distance > 1e-9) CHECK((s.normal - at.normal).norm() < 1e-9);
      CHECK(s.distance <= sampled + 1e-12);
      CHECK(s.distance >= sampled - (b - a).norm() / samples - 1e-12);
      if (s.distance < 0) ++crossing;
    }
  }
  CHECK(crossing > 50);
}
