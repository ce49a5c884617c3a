// The planners' KinematicModel (pure Eigen) against Simbody's own kinematics of the same URDF:
// link poses and station Jacobians to 1e-9 on random configurations, and the Jacobian against
// finite differences of the model's own forward kinematics.
#include <doctest/doctest.h>

#include <random>

#include "WorldTestUtil.h"
#include "relact/ShapeGeometry.h"
#include "world/SimbodyRobot.h"
#include "world/UrdfRobot.h"

using namespace relact;
using namespace relact::internal;

namespace {

struct SimbodyReference {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimbodyRobot robot;
  SimTK::State state;

  SimbodyReference(const RobotDescription& description, const Eigen::Isometry3d& base) {
    robot = addRobotToSimbody(matter, forces, description, base);
    state = system.realizeTopology();
  }
  void setQ(const Eigen::VectorXd& q) {
    setConfiguration(state, robot, q);
    system.realize(state, SimTK::Stage::Position);
  }
  /// Puts a free base at a random pose (relative to its joint frame); returns its world pose.
  Eigen::Isometry3d moveFloatingBase(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1, 1);
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() << u(rng), u(rng), u(rng);
    X.linear() = Eigen::AngleAxisd(3 * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized())
                     .toRotationMatrix();
    robot.floating.setQToFitTransform(state, toSimbody(X));
    system.realize(state, SimTK::Stage::Position);
    return fromSimbody(robot.floating.getBodyTransform(state));
  }
  Eigen::MatrixXd stationJacobian(int link, const Eigen::Vector3d& station) const {
    SimTK::Matrix J;
    matter.calcStationJacobian(state, robot.links[link].getMobilizedBodyIndex(), toSimbody(station),
                               J);
    Eigen::MatrixXd out(3, robot.coordinates.size());
    for (std::size_t i = 0; i < robot.coordinates.size(); ++i) {
      const int u = robot.uIndex(state, i);
      for (int r = 0; r < 3; ++r) out(r, static_cast<Eigen::Index>(i)) = J(r, u);
    }
    // A mimic joint moves with its leader: u_mimic = multiplier u_leader.
    for (const SimbodyRobot::Mimic& m : robot.mimics) {
      const int u = m.body.getFirstUIndex(state);
      for (int r = 0; r < 3; ++r) out(r, m.leader) += m.multiplier * J(r, u);
    }
    return out;
  }
};

Eigen::VectorXd randomConfiguration(const KinematicModel& model, std::mt19937& rng) {
  Eigen::VectorXd q(model.dof());
  for (int i = 0; i < model.dof(); ++i) {
    const double lo = std::isfinite(model.lowerLimits()[i]) ? model.lowerLimits()[i] : -3.14;
    const double hi = std::isfinite(model.upperLimits()[i]) ? model.upperLimits()[i] : 3.14;
    q[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
  }
  return q;
}

void compareWithSimbody(const std::string& urdf, const Eigen::Isometry3d& base) {
  const RobotDescription description = loadRobotDescription(urdf);
  const auto model = buildKinematicModel(description, {}, base);
  SimbodyReference reference(description, base);
  KinematicData data = model->createData();
  std::mt19937 rng(42);
  const Eigen::Vector3d station(0.03, -0.02, 0.05);
  double worstPose = 0, worstJacobian = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(*model, rng);
    reference.setQ(q);
    if (model->floatingLink() >= 0) data.floatingBase = reference.moveFloatingBase(rng);
    model->forwardKinematics(q, data);
    for (int l = 0; l < static_cast<int>(model->linkNames().size()); ++l) {
      const Eigen::Isometry3d simbody =
          fromSimbody(reference.robot.links[l].getBodyTransform(reference.state));
      worstPose =
          std::max(worstPose, (simbody.matrix() - data.linkPose[l].matrix()).cwiseAbs().maxCoeff());
      Eigen::MatrixXd J(3, model->dof());
      model->pointJacobian(data, l, station, J);
      worstJacobian = std::max(worstJacobian,
                               (J - reference.stationJacobian(l, station)).cwiseAbs().maxCoeff());
    }
  }
  CAPTURE(urdf);
  CHECK(worstPose < 1e-9);
  CHECK(worstJacobian < 1e-9);
}

/// Central differences of the model's forward kinematics: the analytic Jacobian of a frame on
/// the last link, to 1e-6 (the truncation error of a 1e-6 step is ~1e-12 rad^-2 * h^2).
void compareWithFiniteDifferences(const std::string& urdf) {
  const RobotDescription description = loadRobotDescription(urdf);
  FrameAlias tool;
  tool.name = "tool";
  tool.link = description.links.back().name;
  tool.pos = Eigen::Vector3d(0.01, 0.02, 0.1);
  const auto model = buildKinematicModel(description, {tool});
  const int frame = model->frameId("tool");
  REQUIRE(frame >= 0);
  KinematicData data = model->createData();
  std::mt19937 rng(7);
  const double h = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(*model, rng);
    model->forwardKinematics(q, data);
    Eigen::MatrixXd J(3, model->dof());
    model->framePositionJacobian(data, frame, J);
    Eigen::MatrixXd numeric(3, model->dof());
    for (int i = 0; i < model->dof(); ++i) {
      Eigen::VectorXd plus = q, minus = q;
      plus[i] += h;
      minus[i] -= h;
      model->forwardKinematics(plus, data);
      const Eigen::Vector3d up = model->framePose(data, frame).translation();
      model->forwardKinematics(minus, data);
      const Eigen::Vector3d down = model->framePose(data, frame).translation();
      numeric.col(i) = (up - down) / (2 * h);
    }
    CAPTURE(urdf);
    CHECK((J - numeric).cwiseAbs().maxCoeff() < 1e-6);
  }
}

Eigen::Isometry3d someBase() {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() << 0.3, -0.2, 0.1;
  base.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  return base;
}

}  // namespace

TEST_SUITE("world.kinematics") {
  TEST_CASE("arm7: KinematicModel matches Simbody's body transforms and station Jacobians") {
    compareWithSimbody(relact::test::robotPath("arm7.urdf"), Eigen::Isometry3d::Identity());
    compareWithSimbody(relact::test::robotPath("arm7.urdf"), someBase());
  }

  TEST_CASE("planar2: KinematicModel matches Simbody (with a fixed joint)") {
    compareWithSimbody(relact::test::robotPath("planar2.urdf"), someBase());
  }

  TEST_CASE("iiwa (third-party URDF): KinematicModel matches Simbody" *
            doctest::skip(!relact::test::haveIiwa())) {
    compareWithSimbody(relact::test::iiwaPath(), Eigen::Isometry3d::Identity());
  }

  TEST_CASE("Jacobians match finite differences") {
    compareWithFiniteDifferences(relact::test::robotPath("arm7.urdf"));
    compareWithFiniteDifferences(relact::test::robotPath("planar2.urdf"));
    if (relact::test::haveIiwa()) compareWithFiniteDifferences(relact::test::iiwaPath());
  }

  TEST_CASE("prismatic and continuous joints match Simbody") {
    const relact::test::TempFile urdf("mixed.urdf", R"(<?xml version="1.0"?>
<robot name="mixed">
  <link name="base"/>
  <joint name="slide" type="prismatic">
    <parent link="base"/><child link="carriage"/>
    <origin xyz="0.1 0 0.2" rpy="0.3 0 0"/><axis xyz="1 1 0"/>
    <limit lower="-0.5" upper="0.5" effort="100" velocity="1"/>
  </joint>
  <link name="carriage">
    <inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="spin" type="continuous">
    <parent link="carriage"/><child link="wheel"/>
    <origin xyz="0 0.1 0" rpy="0 0.5 1.0"/><axis xyz="0 0.6 0.8"/>
  </joint>
  <link name="wheel">
    <inertial><origin xyz="0.05 0 0"/><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <collision><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
</robot>
)");
    compareWithSimbody(urdf.path(), someBase());
    compareWithFiniteDifferences(urdf.path());
  }
}

// Every URDF joint type: a free base, a tilted planar joint, revolute and prismatic joints with
// mimic joints that follow them (one mimics a leader that comes after it in the tree).
TEST_SUITE("world.kinematics") {
  TEST_CASE("floating, planar and mimic joints match Simbody") {
    const char* inertial =
        R"(<inertial><origin xyz="0.02 0.01 0.03"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>)";
    std::string text = R"(<robot name="alltypes">
  <link name="world"/>
  <joint name="free" type="floating"><parent link="world"/><child link="torso"/><origin xyz="0 0 1" rpy="0.1 0.2 0.3"/></joint>
  <link name="torso">INERTIAL</link>
  <joint name="base" type="planar"><parent link="torso"/><child link="cart"/>
    <origin xyz="0.1 0.2 0" rpy="0.3 -0.2 0.5"/><axis xyz="0 0.3 1"/><limit effort="100" velocity="1"/></joint>
  <link name="cart">INERTIAL</link>
  <joint name="finger" type="revolute"><parent link="cart"/><child link="fingerlink"/>
    <origin xyz="0 0.1 0.05"/><axis xyz="1 0 0"/><limit lower="-2" upper="2" effort="10" velocity="1"/>
    <mimic joint="elbow" multiplier="-0.5" offset="0.2"/></joint>
  <link name="fingerlink">INERTIAL</link>
  <joint name="elbow" type="revolute"><parent link="cart"/><child link="arm"/>
    <origin xyz="0.2 0 0.1" rpy="0 0.4 0"/><axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="10" velocity="1"/></joint>
  <link name="arm">INERTIAL</link>
  <joint name="slide" type="prismatic"><parent link="arm"/><child link="slider"/>
    <origin xyz="0.3 0 0"/><axis xyz="1 0 0"/><limit lower="-0.2" upper="0.2" effort="10" velocity="1"/></joint>
  <link name="slider">INERTIAL</link>
  <joint name="twin" type="prismatic"><parent link="arm"/><child link="twinlink"/>
    <origin xyz="0.3 0.05 0"/><axis xyz="0 0 1"/><limit lower="-0.4" upper="0.4" effort="10" velocity="1"/>
    <mimic joint="slide" multiplier="2"/></joint>
  <link name="twinlink">INERTIAL</link>
</robot>)";
    for (std::size_t at = text.find("INERTIAL"); at != std::string::npos; at = text.find("INERTIAL"))
      text.replace(at, 8, inertial);
    const relact::test::TempFile urdf("alltypes.urdf", text);
    const RobotDescription description = loadRobotDescription(urdf.path());
    const auto model = buildKinematicModel(description, {});
    // The free base is state, the mimic joints follow: x, y, yaw, elbow, slide.
    REQUIRE(model->dof() == 5);
    CHECK(model->jointNames() ==
          std::vector<std::string>{"base_x", "base_y", "base_yaw", "elbow", "slide"});
    CHECK(model->linkNames()[model->floatingLink()] == "torso");
    CHECK_FALSE(model->linkMoves(model->floatingLink()));
    compareWithSimbody(urdf.path(), someBase());
    compareWithFiniteDifferences(urdf.path());
  }

  TEST_CASE("a floating joint below the root, or a mimic of a missing joint, is refused") {
    const relact::test::TempFile deep("deepfloat.urdf", R"(<robot name="d"><link name="a"/>
  <joint name="j" type="fixed"><parent link="a"/><child link="b"/></joint><link name="b"/>
  <joint name="f" type="floating"><parent link="b"/><child link="c"/></joint><link name="c"/></robot>)");
    CHECK_THROWS_WITH(loadRobotDescription(deep.path()), doctest::Contains("must attach the root"));
    const relact::test::TempFile mimic("badmimic.urdf", R"(<robot name="d"><link name="a"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="nothere"/></joint><link name="b"/></robot>)");
    CHECK_THROWS_WITH(loadRobotDescription(mimic.path()), doctest::Contains("'nothere'"));
  }
}

// The planners' distances (KinematicModel::distance) against the simulation's contact geometry:
// the sphere on planar2's forearm, placed by Simbody, measured by the shared shape geometry.
TEST_SUITE("world.kinematics") {
  TEST_CASE("link-object distances match the simulation's contact geometry; gradients match FD") {
    const RobotDescription description =
        loadRobotDescription(relact::test::robotPath("planar2.urdf"));
    const auto model = buildKinematicModel(description, {});
    SimbodyReference reference(description, Eigen::Isometry3d::Identity());
    int sphere = -1;  // planar2's forearm-tip sphere: a == b
    for (std::size_t i = 0; i < model->collisionBodies().size(); ++i) {
      const CollisionBody& body = model->collisionBodies()[i];
      if (body.link == 2 && (body.a - body.b).norm() < 1e-12) sphere = static_cast<int>(i);
    }
    REQUIRE(sphere >= 0);
    const CollisionBody& body = model->collisionBodies()[sphere];
    std::vector<ObjectInfo> objects(3);
    objects[0].shape.type = ShapeType::Box;
    objects[0].shape.size = Eigen::Vector3d(0.3, 0.4, 0.2);
    objects[0].pose.translation() << 0.6, 0.05, -0.2;
    objects[0].pose.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    objects[1].shape.type = ShapeType::Sphere;
    objects[1].shape.radius = 0.1;
    objects[1].pose.translation() << 0.3, 0.0, 0.5;
    objects[2].shape.type = ShapeType::Cylinder;
    objects[2].shape.radius = 0.05;
    objects[2].shape.length = 0.3;
    objects[2].pose.translation() << -0.4, 0.02, 0.2;
    KinematicData data = model->createData();
    std::mt19937 rng(3);
    for (int trial = 0; trial < 30; ++trial) {
      const Eigen::VectorXd q = randomConfiguration(*model, rng);
      model->forwardKinematics(q, data);
      reference.setQ(q);
      const SimTK::Vec3 center =
          reference.robot.links[body.link].getBodyTransform(reference.state) * toSimbody(body.a);
      for (const ObjectInfo& object : objects) {
        const SimTK::Vec3 local = ~toSimbody(object.pose) * center;
        const double expected =
            shapeDistanceLocal(object.shape, fromSimbody(local)).distance - body.radius;
        Eigen::VectorXd gradient(model->dof());
        const double d = model->distance(data, sphere, object, gradient);
        CAPTURE(static_cast<int>(object.shape.type));
        CHECK(d == doctest::Approx(expected).epsilon(1e-9).scale(1));
        // Gradient against central differences of the model's own distance.
        const double h = 1e-6;
        for (int i = 0; i < model->dof(); ++i) {
          Eigen::VectorXd plus = q, minus = q;
          plus[i] += h;
          minus[i] -= h;
          Eigen::VectorXd unused(model->dof());
          KinematicData other = model->createData();
          model->forwardKinematics(plus, other);
          const double up = model->distance(other, sphere, object, unused);
          model->forwardKinematics(minus, other);
          const double down = model->distance(other, sphere, object, unused);
          CHECK(gradient[i] == doctest::Approx((up - down) / (2 * h)).epsilon(1e-5).scale(1));
        }
      }
    }
  }
}
