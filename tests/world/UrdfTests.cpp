// URDF loading: shipped robots, the third-party iiwa with missing meshes, massless links,
// and errors that name the file and urdfdom's complaint.
#include <doctest/doctest.h>

#include "WorldTestUtil.h"
#include "common/InputError.h"
#include "world/UrdfRobot.h"

using namespace relact;
using namespace relact::internal;
using relact::test::TempFile;

namespace {

bool anyContains(const std::vector<std::string>& lines, const std::string& text) {
  for (const std::string& line : lines)
    if (line.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_SUITE("world.urdf") {
  TEST_CASE("arm7 is a 7-DOF arm with the iiwa's lengths, limits and efforts") {
    const RobotDescription robot = loadRobotDescription(relact::test::robotPath("arm7.urdf"));
    CHECK(robot.warnings.empty());
    const auto model = buildKinematicModel(robot, {});
    REQUIRE(model->dof() == 7);
    CHECK(model->linkNames().front() == "link0");
    CHECK(model->linkNames().back() == "link7");
    CHECK(model->jointNames()[0] == "joint1");
    CHECK(model->effortLimits()[0] == doctest::Approx(320));
    CHECK(model->effortLimits()[6] == doctest::Approx(40));
    CHECK(model->upperLimits()[1] == doctest::Approx(2.0944));
    // Straight up at q = 0: flange at 0.36 + 0.42 + 0.4 + 0.126.
    KinematicData data = model->createData();
    model->forwardKinematics(Eigen::VectorXd::Zero(7), data);
    const Eigen::Vector3d flange = data.linkPose.back() * Eigen::Vector3d(0, 0, 0.045);
    CHECK(flange.z() == doctest::Approx(1.306));
    CHECK(flange.head<2>().norm() < 1e-12);
    // Every moving link has collision bodies, from its cylinders.
    for (int link = 1; link <= 7; ++link) {
      bool found = false;
      for (const CollisionBody& body : model->collisionBodies()) found |= body.link == link;
      CHECK(found);
    }
  }

  TEST_CASE("the iiwa loads with its missing meshes approximated and a warning" *
            doctest::skip(!relact::test::haveIiwa())) {
    const RobotDescription robot = loadRobotDescription(relact::test::iiwaPath());
    CHECK(robot.links.size() == 8);
    CHECK(anyContains(robot.warnings, "meshes/link_3.stl"));
    CHECK(anyContains(robot.warnings, "approximated"));
    const auto model = buildKinematicModel(robot, {});
    CHECK(model->dof() == 7);
    // link3 -> joint4 at 0.2155 m: one capsule from the link origin to the joint origin.
    bool found = false;
    for (const CollisionBody& body : model->collisionBodies())
      if (body.link == 3) found |= std::abs((body.b - body.a).norm() - 0.2155) < 1e-9;
    CHECK(found);
  }

  TEST_CASE(
      "a massless moving link gets a tiny inertia and a warning; a massless tool frame is welded") {
    const TempFile urdf("massless.urdf", R"(<robot name="m">
  <link name="base"/>
  <joint name="j" type="revolute"><parent link="base"/><child link="ghost"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="ghost"/>
  <joint name="t" type="fixed"><parent link="ghost"/><child link="tool"/><origin xyz="0 0 0.1"/></joint>
  <link name="tool"/>
</robot>)");
    const RobotDescription robot = loadRobotDescription(urdf.path());
    CHECK(anyContains(robot.warnings, "'ghost' has no mass"));
    CHECK_FALSE(anyContains(robot.warnings, "'tool'"));
    CHECK(robot.links[1].mass > 0);
    CHECK(robot.links[2].mass == 0);
    // And it simulates.
    internal::WorldSpec spec;
    spec.robot = internal::RobotSpec{};
    spec.robot->urdfPath = urdf.path();
    auto world = SimWorld::create(spec);
    world->advanceTo(0.1);
    CHECK(world->robot()->state().q.allFinite());
  }

  TEST_CASE("malformed XML: InputError naming the file and urdfdom's complaint") {
    const TempFile urdf("broken.urdf", "<robot name='x'><link name='a'></robot>");
    try {
      loadRobotDescription(urdf.path());
      FAIL("no error");
    } catch (const InputError& e) {
      CHECK(e.file() == urdf.path());
      CHECK(std::string(e.what()).find(urdf.path()) != std::string::npos);
      CHECK(e.message().find("invalid URDF") != std::string::npos);
      CHECK(e.message().find("end tag") != std::string::npos);  // TinyXML, through urdfdom
    }
  }

  TEST_CASE("a URDF that is valid XML but not a valid robot names the problem") {
    const TempFile urdf("nolimits.urdf", R"(<robot name="r"><link name="a"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/></joint>
  <link name="b"/></robot>)");
    try {
      loadRobotDescription(urdf.path());
      FAIL("no error");
    } catch (const InputError& e) {
      CHECK(e.file() == urdf.path());
      CHECK(e.message().find("limit") != std::string::npos);
    }
  }

  TEST_CASE("a missing URDF file: InputError naming it") {
    CHECK_THROWS_WITH_AS(loadRobotDescription("/nonexistent/robot.urdf"),
                         doctest::Contains("/nonexistent/robot.urdf"), InputError);
  }

  TEST_CASE("a frame alias on an unknown link names the scenario line") {
    FrameAlias alias;
    alias.name = "endeff";
    alias.link = "link9";
    alias.where = {"scene.yaml", 7, 5};
    try {
      loadKinematicModel(relact::test::robotPath("arm7.urdf"), {alias});
      FAIL("no error");
    } catch (const InputError& e) {
      CHECK(e.file() == "scene.yaml");
      CHECK(e.line() == 7);
      CHECK(e.message().find("link9") != std::string::npos);
    }
  }

  TEST_CASE("frame aliases become KinematicModel frames") {
    FrameAlias alias;
    alias.name = "endeff";
    alias.link = "link7";
    alias.pos = Eigen::Vector3d(0, 0, 0.1);
    const auto model = loadKinematicModel(relact::test::robotPath("arm7.urdf"), {alias});
    const int id = model->frameId("endeff");
    REQUIRE(id >= 0);
    KinematicData data = model->createData();
    model->forwardKinematics(Eigen::VectorXd::Zero(7), data);
    CHECK(model->framePose(data, id).translation().z() == doctest::Approx(1.261 + 0.1));
  }
}
