// Inertias as people write them: a triangle inequality broken by a little is repaired to the
// nearest physical inertia with a one-line warning; `repair_inertia: false` makes it an error.
#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>

#include "WorldTestUtil.h"
#include "common/InputError.h"
#include "world/InertiaRepair.h"
#include "world/UrdfRobot.h"

using namespace relact;
using namespace relact::internal;
using relact::test::TempFile;

namespace {

/// A one-link pendulum whose link has the given principal moments (rotated off the link axes).
std::string pendulum(double ixx, double iyy, double izz) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized()).matrix();
  const Eigen::Matrix3d I = R * Eigen::Vector3d(ixx, iyy, izz).asDiagonal() * R.transpose();
  char inertia[256];
  std::snprintf(inertia, sizeof inertia,
                R"(<inertia ixx="%.12g" ixy="%.12g" ixz="%.12g" iyy="%.12g" iyz="%.12g" izz="%.12g"/>)",
                I(0, 0), I(0, 1), I(0, 2), I(1, 1), I(1, 2), I(2, 2));
  return std::string(R"(<robot name="p"><link name="base"/>
  <joint name="hinge" type="continuous"><parent link="base"/><child link="forearm"/><axis xyz="0 1 0"/>
    <limit effort="20" velocity="5"/></joint>
  <link name="forearm"><inertial><origin xyz="0 0 -0.3"/><mass value="1.5"/>)") +
         inertia + "</inertial></link></robot>";
}

Eigen::Vector3d principalMoments(const Eigen::Matrix3d& I) {
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
}

}  // namespace

TEST_SUITE("world.robots") {
  TEST_CASE("checkInertia: a physical tensor is left alone, a slightly broken one projected") {
    CHECK(checkInertia(Eigen::Vector3d(0.01, 0.02, 0.025).asDiagonal().toDenseMatrix()).physical);
    // A thin rod (I1 + I2 == I3 up to rounding) is physical.
    CHECK(checkInertia(Eigen::Vector3d(0.0, 0.02, 0.02).asDiagonal().toDenseMatrix()).physical);
    const InertiaCheck c =
        checkInertia(Eigen::Vector3d(0.01, 0.01, 0.0212).asDiagonal().toDenseMatrix());
    CHECK_FALSE(c.physical);
    CHECK(c.repairable);
    const Eigen::Vector3d m = principalMoments(c.repaired);
    CHECK(m[0] + m[1] >= m[2]);
    // The nearest point of the plane I1 + I2 = I3: each moment moves by a third of the excess.
    CHECK(m[0] == doctest::Approx(0.01 + 0.0012 / 3).epsilon(1e-6));
    CHECK(m[2] == doctest::Approx(0.0212 - 0.0012 / 3).epsilon(1e-6));
    CHECK_FALSE(checkInertia(Eigen::Vector3d(0.01, 0.01, 0.1).asDiagonal().toDenseMatrix())
                    .repairable);
  }

  TEST_CASE("a URDF inertia off by a little: repaired, one warning naming the link, simulates") {
    const TempFile urdf("off_inertia.urdf", pendulum(0.01, 0.012, 0.0235));
    const RobotDescription robot = loadRobotDescription(urdf.path());
    REQUIRE(robot.warnings.size() == 1);
    const std::string& warning = robot.warnings[0];
    CHECK(warning.find("link 'forearm'") != std::string::npos);
    CHECK(warning.find("repaired") != std::string::npos);
    CHECK(warning.find("principal moments now") != std::string::npos);
    CHECK(warning.find('\n') == std::string::npos);
    const Eigen::Vector3d m = principalMoments(robot.links[1].inertia);
    CHECK(m[0] + m[1] >= m[2]);
    CHECK((m - Eigen::Vector3d(0.01, 0.012, 0.0235)).cwiseAbs().maxCoeff() < 0.0006);
    const internal::WorldSpec spec = relact::test::parseWorld(
        "robot: { urdf: " + urdf.path() + ", driver: { enabled: false } }\nfloor: false");
    auto world = SimWorld::create(spec);
    world->advanceTo(0.2);
    CHECK(world->robot()->state().q.allFinite());
  }

  TEST_CASE("repair_inertia: false makes it an error naming the file, the link and the key") {
    const TempFile urdf("off_inertia_strict.urdf", pendulum(0.01, 0.012, 0.0235));
    const internal::WorldSpec spec =
        relact::test::parseWorld("robot: { urdf: " + urdf.path() + ", repair_inertia: false }");
    CHECK_FALSE(spec.robot->repairInertia);
    try {
      SimWorld::create(spec);
      FAIL("no error");
    } catch (const InputError& e) {
      CHECK(e.file() == urdf.path());
      CHECK(e.message().find("link 'forearm'") != std::string::npos);
      CHECK(e.message().find("repair_inertia") != std::string::npos);
    }
  }

  TEST_CASE("an inertia far from physical is refused even when repair is on") {
    const TempFile urdf("bad_inertia.urdf", pendulum(0.01, 0.01, 0.1));
    CHECK_THROWS_WITH_AS(loadRobotDescription(urdf.path()),
                         doctest::Contains("too far from a physical one"), InputError);
  }
}

TEST_SUITE("world.robots") {
  TEST_CASE("the shipped PR2-class and humanoid load with their inertias repaired") {
    const RobotDescription pr2 = loadRobotDescription(relact::test::robotPath("mobile_manipulator.urdf"));
    int repaired = 0;
    for (const std::string& w : pr2.warnings) repaired += w.find("unphysical inertia") != std::string::npos;
    CHECK(repaired == 2);
    const auto pr2Model = buildKinematicModel(pr2, {});
    // base x, y, yaw + torso + 2 x 7 arm joints + 2 grippers (the second fingers mimic) + head.
    CHECK(pr2Model->dof() == 22);
    CHECK(pr2Model->floatingLink() == -1);
    const RobotDescription humanoid = loadRobotDescription(relact::test::robotPath("humanoid.urdf"));
    repaired = 0;
    for (const std::string& w : humanoid.warnings)
      repaired += w.find("unphysical inertia") != std::string::npos;
    CHECK(repaired == 4);
    const auto humanoidModel = buildKinematicModel(humanoid, {});
    CHECK(humanoidModel->dof() == 23);
    CHECK(humanoidModel->linkNames()[humanoidModel->floatingLink()] == "pelvis");
    // The humanoid lands on its feet and stays up for a while under the joint driver.
    auto world = SimWorld::create(relact::test::parseWorld(
        "robot: { urdf: " + relact::test::robotPath("humanoid.urdf") + " }"));
    world->advanceTo(0.5);
    const RobotState s = world->robot()->state();
    CHECK(s.q.allFinite());
    CHECK(s.basePose.translation().z() > 0.6);  // standing: the pelvis starts at 0.655 m
  }
}
