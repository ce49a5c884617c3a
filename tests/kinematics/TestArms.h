#pragma once
// Hand-built kinematic models for tests: a planar 2-link arm and a KUKA iiwa-like 7-DOF arm
// (the published iiwa 14 joint origins), both with capsule collision bodies.
#include <relact/KinematicModel.h>

#include <cmath>
#include <random>

namespace relact::testarms {

inline Eigen::Isometry3d transform(double x, double y, double z, double roll = 0, double pitch = 0,
                                   double yaw = 0) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  T.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

inline KinematicJoint revolute(const std::string& name, int parent, int child,
                               const Eigen::Isometry3d& origin, double limit) {
  KinematicJoint j;
  j.name = name;
  j.type = JointType::Revolute;
  j.parentLink = parent;
  j.childLink = child;
  j.origin = origin;
  j.axis = Eigen::Vector3d::UnitZ();
  j.lower = -limit;
  j.upper = limit;
  j.velocity = 1.5;
  j.effort = 100;
  return j;
}

/// Two links of lengths l1, l2 rotating about z in the xy plane; frame "tip" at the end.
inline KinematicModel planar2(double l1, double l2) {
  std::vector<KinematicJoint> joints = {revolute("j1", 0, 1, transform(0, 0, 0), 3.0),
                                        revolute("j2", 1, 2, transform(l1, 0, 0), 3.0)};
  std::vector<CollisionBody> bodies = {{1, {0, 0, 0}, {l1, 0, 0}, 0.05},
                                       {2, {0, 0, 0}, {l2, 0, 0}, 0.05}};
  KinematicModel m({"base", "link1", "link2"}, joints, bodies, Eigen::Isometry3d::Identity());
  m.addFrame("tip", 2, transform(l2, 0, 0));
  return m;
}

/// iiwa 14 kinematics: link0 at the origin, link7 the flange; frame "endeff" 0.1 m beyond it.
inline KinematicModel iiwa7() {
  const double pi = M_PI, deg = pi / 180;
  std::vector<KinematicJoint> joints = {
      revolute("joint1", 0, 1, transform(0, 0, 0.1575), 170 * deg),
      revolute("joint2", 1, 2, transform(0, 0, 0.2025, pi / 2, 0, pi), 120 * deg),
      revolute("joint3", 2, 3, transform(0, 0.2045, 0, pi / 2, 0, pi), 170 * deg),
      revolute("joint4", 3, 4, transform(0, 0, 0.2155, pi / 2, 0, 0), 120 * deg),
      revolute("joint5", 4, 5, transform(0, 0.1845, 0, -pi / 2, pi, 0), 170 * deg),
      revolute("joint6", 5, 6, transform(0, 0, 0.2155, pi / 2, 0, 0), 120 * deg),
      revolute("joint7", 6, 7, transform(0, 0.081, 0, -pi / 2, pi, 0), 175 * deg)};
  // Capsules from each link's origin to the next joint's origin (in the link frame).
  std::vector<CollisionBody> bodies = {
      {1, {0, 0, 0}, {0, 0, 0.2025}, 0.07}, {2, {0, 0, 0}, {0, 0.2045, 0}, 0.07},
      {3, {0, 0, 0}, {0, 0, 0.2155}, 0.06}, {4, {0, 0, 0}, {0, 0.1845, 0}, 0.06},
      {5, {0, 0, 0}, {0, 0, 0.2155}, 0.05}, {6, {0, 0, 0}, {0, 0.081, 0}, 0.05},
      {7, {0, 0, 0}, {0, 0, 0.1}, 0.04}};
  std::vector<std::string> links;
  for (int i = 0; i <= 7; ++i) links.push_back("link" + std::to_string(i));
  KinematicModel m(links, joints, bodies, Eigen::Isometry3d::Identity());
  m.addFrame("endeff", 7, transform(0, 0, 0.1));
  return m;
}

/// The kinematics of configs/robots/arm7.urdf (iiwa 14 lengths, every link straight up at
/// q = 0, axes z y z -y z y z); collision cylinders approximated by capsules on their axes.
inline KinematicModel arm7() {
  const double deg = M_PI / 180;
  const double z[7] = {0.1575, 0.2025, 0.2045, 0.2155, 0.1845, 0.2155, 0.081};
  const Eigen::Vector3d axes[7] = {{0, 0, 1}, {0, 1, 0}, {0, 0, 1}, {0, -1, 0},
                                   {0, 0, 1}, {0, 1, 0}, {0, 0, 1}};
  const double limits[7] = {170 * deg, 120 * deg, 170 * deg, 120 * deg,
                            170 * deg, 120 * deg, 175 * deg};
  const double length[7] = {0.2025, 0.2045, 0.2155, 0.1845, 0.2155, 0.081, 0.045};
  const double radius[7] = {0.07, 0.07, 0.07, 0.065, 0.06, 0.06, 0.05};
  std::vector<KinematicJoint> joints;
  std::vector<CollisionBody> bodies;
  std::vector<std::string> links = {"link0"};
  for (int i = 0; i < 7; ++i) {
    KinematicJoint j =
        revolute("joint" + std::to_string(i + 1), i, i + 1, transform(0, 0, z[i]), limits[i]);
    j.axis = axes[i];
    joints.push_back(j);
    links.push_back("link" + std::to_string(i + 1));
    bodies.push_back({i + 1, {0, 0, 0}, {0, 0, length[i]}, radius[i]});
  }
  KinematicModel m(links, joints, bodies, Eigen::Isometry3d::Identity());
  m.addFrame("endeff", 7, transform(0, 0, 0.1));
  return m;
}

/// A uniformly random configuration inside the joint limits.
inline Eigen::VectorXd randomConfiguration(const KinematicModel& m, std::mt19937& rng) {
  Eigen::VectorXd q(m.dof());
  for (int i = 0; i < m.dof(); ++i) {
    std::uniform_real_distribution<double> u(m.lowerLimits()[i], m.upperLimits()[i]);
    q[i] = u(rng);
  }
  return q;
}

/// The scene of SPEC §8: a table, the target objA resting on it, and an obstacle box between
/// the arm and objA.
inline std::vector<ObjectInfo> referenceScene() {
  auto box = [](const char* name, Eigen::Vector3d size, Eigen::Vector3d pos) {
    ObjectInfo o;
    o.name = name;
    o.shape.type = ShapeType::Box;
    o.shape.size = size;
    o.pose.translation() = pos;
    return o;
  };
  ObjectInfo objA;
  objA.name = "objA";
  objA.shape.type = ShapeType::Sphere;
  objA.shape.radius = 0.03;
  objA.pose.translation() = Eigen::Vector3d(0.55, 0.25, 0.055);
  objA.fixed = false;
  return {box("table", {1.2, 0.8, 0.05}, {0.5, 0, 0}), objA,
          box("obstacle", {0.05, 0.3, 0.3}, {0.5, 0, 0.175})};
}

}  // namespace relact::testarms
