// One shape geometry: the simulation's contact (what SimWorld::contacts() reports) and the
// planners' distance (KinematicModel::distance) agree on every pair of a robot collision body
// (sphere, capsule) and an object shape (box, sphere, cylinder, capsule), in random poses.
#include <doctest/doctest.h>

#include <random>

#include "WorldTestUtil.h"
#include "relact/ShapeGeometry.h"

using namespace relact;
using namespace relact::internal;

namespace {

/// Two links on prismatic joints (the world gives links welded to the ground no contact): a
/// 5 cm sphere at (0, 0, 1) and a 3 cm cylinder of 0.2 m, i.e. a capsule, at (1, 0, 1).
const char* kProbeUrdf = R"(<robot name="probe">
  <link name="base"/>
  <joint name="js" type="prismatic"><parent link="base"/><child link="ball"/>
    <origin xyz="0 0 1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="100" velocity="1"/></joint>
  <link name="ball">
    <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <joint name="jr" type="prismatic"><parent link="base"/><child link="rod"/>
    <origin xyz="1 0 1"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="100" velocity="1"/></joint>
  <link name="rod">
    <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><cylinder radius="0.03" length="0.2"/></geometry></collision>
  </link>
</robot>)";

Shape shapeOf(ShapeType type) {
  Shape s;
  s.type = type;
  s.size = Eigen::Vector3d(0.3, 0.2, 0.12);
  s.radius = type == ShapeType::Sphere ? 0.1 : 0.06;
  s.length = 0.25;
  return s;
}

Eigen::Isometry3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() =
      Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
  return pose;
}

/// Puts the shape (rotation kept) on the ray from `point` along `dir` where its signed distance
/// to `point` is `distance` (bisection: the distance grows along the ray from inside the shape).
void placeAt(ObjectInfo& object, const Eigen::Vector3d& point, const Eigen::Vector3d& dir,
             double distance) {
  double lo = 0, hi = boundingRadius(object.shape) + std::abs(distance) + 1;
  for (int i = 0; i < 200; ++i) {
    const double mid = (lo + hi) / 2;
    object.pose.translation() = point + mid * dir;
    (shapeDistance(object.shape, object.pose, point).distance < distance ? lo : hi) = mid;
  }
}

struct Measured {
  double world = 0;  ///< the deepest contact of the link with the object, 0 when none
  double planner = 0;  ///< -KinematicModel::distance, positive when penetrating
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

Measured measure(const std::string& urdf, const ObjectInfo& object, const std::string& link) {
  WorldSpec spec = relact::test::parseWorld("floor: false\ngravity: 0\nrobot:\n  urdf: " + urdf);
  ObjectSpec o;
  o.info = object;
  o.info.name = "target";
  spec.objects.push_back(o);
  auto world = SimWorld::create(spec);
  Measured out;
  for (const ContactInfo& c : world->contacts())
    if (c.bodyA == link && c.bodyB == "target") {
      out.world = c.depth;
      out.point = c.point;
    }
  const KinematicModel& model = world->robot()->model();
  KinematicData data = model.createData();
  model.forwardKinematics(world->robot()->state().q, data);
  Eigen::VectorXd gradient(model.dof());
  for (int b = 0; b < static_cast<int>(model.collisionBodies().size()); ++b)
    if (model.linkNames()[model.collisionBodies()[b].link] == link)
      out.planner = -model.distance(data, b, object, gradient);
  return out;
}

}  // namespace

TEST_SUITE("world.geometry") {
  TEST_CASE("contact depth and planning distance agree for every body and shape pair") {
    const relact::test::TempFile urdf("probe.urdf", kProbeUrdf);
    std::mt19937 rng(17);
    std::normal_distribution<double> n(0, 1);
    std::uniform_real_distribution<double> depth(-0.004, 0.008);  // apart, touching, inside
    int touching = 0;
    for (ShapeType type :
         {ShapeType::Box, ShapeType::Sphere, ShapeType::Cylinder, ShapeType::Capsule}) {
      for (int trial = 0; trial < 6; ++trial) {
        CAPTURE(shapeTypeName(type));
        CAPTURE(trial);
        ObjectInfo object;
        object.shape = shapeOf(type);
        object.pose = randomRotation(rng);
        const Eigen::Vector3d dir = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
        const double d = depth(rng);
        // The ball: a sphere body; the simulation uses the same sphere, so the depth is exact.
        placeAt(object, Eigen::Vector3d(0, 0, 1), dir, 0.05 - d);
        const Measured ball = measure(urdf.path(), object, "ball");
        CHECK(ball.planner == doctest::Approx(d).epsilon(1e-9).scale(1));
        CHECK(ball.world == doctest::Approx(std::max(d, 0.0)).epsilon(1e-9).scale(1));
        if (ball.world > 0) {
          ++touching;
          // The reported point is on the object's surface.
          CHECK(std::abs(shapeDistance(object.shape, object.pose, ball.point).distance) < 1e-9);
        }
        // The rod: a capsule body, which the simulation covers with spheres at most a radius
        // apart (inside the capsule, dipping by at most 13.4 % of its radius between two).
        const Eigen::Vector3d rodEnd(1, 0, 1 + 0.1);
        placeAt(object, rodEnd, dir, -d);
        const Measured rod = measure(urdf.path(), object, "rod");
        CHECK(rod.world <= std::max(rod.planner, 0.0) + 1e-9);
        CHECK(rod.world >= rod.planner - 0.134 * 0.03 - 1e-9);
      }
    }
    CHECK(touching >= 10);  // the random depths did exercise contact
  }

  TEST_CASE("a shape's bounding radius, support and ray entry agree with its signed distance") {
    std::mt19937 rng(5);
    std::normal_distribution<double> n(0, 1);
    for (ShapeType type :
         {ShapeType::Box, ShapeType::Sphere, ShapeType::Cylinder, ShapeType::Capsule}) {
      CAPTURE(shapeTypeName(type));
      const Shape s = shapeOf(type);
      const BoundingCapsule capsule = boundingCapsule(s);
      for (int trial = 0; trial < 50; ++trial) {
        const Eigen::Vector3d dir = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
        // The surface point in `dir`: found by the ray from outside towards the centre.
        const double far = boundingRadius(s) + 1;
        const std::optional<double> t = rayEntryLocal(s, far * dir, -dir);
        REQUIRE(t.has_value());
        const Eigen::Vector3d surface = (far - *t) * dir;
        CHECK(std::abs(shapeDistanceLocal(s, surface).distance) < 1e-9);
        CHECK(surface.norm() <= boundingRadius(s) + 1e-12);
        CHECK(surface.dot(dir) <= supportLocal(s, dir) + 1e-12);
        // The bounding capsule contains it.
        const Eigen::Vector3d ab = capsule.b - capsule.a;
        const double u =
            ab.squaredNorm() > 0
                ? std::clamp((surface - capsule.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0)
                : 0.0;
        CHECK((surface - capsule.a - u * ab).norm() <= capsule.radius + 1e-12);
        // A ray that starts inside enters at once; one that passes by misses.
        CHECK(rayEntryLocal(s, Eigen::Vector3d::Zero(), dir) == 0.0);
        const Eigen::Vector3d side = dir.unitOrthogonal();
        CHECK_FALSE(rayEntryLocal(s, far * side + far * dir, -dir).has_value());
      }
    }
  }
}
