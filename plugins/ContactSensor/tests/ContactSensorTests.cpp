// ContactSensor's suite: a real kernel (relact::testing::Harness) with the 7-DOF arm swung
// into a fixed wall by Control, and the wall moved away by a scripted event.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
#include <relact/testing/Harness.h>

#include <Eigen/Core>
#include <cstdio>
#include <string>

using relact::testing::Harness;
using relact::testing::HarnessOptions;

namespace {

const char* kRobot =
    "kernel: { rate_hz: 100 }\n"
    "world:\n"
    "  robot:\n"
    "    urdf: robots/arm7.urdf\n"
    "    q0: [0, -0.4, 0, -2.0, 0, 1.6, 0.8]\n"
    "    frames: { endeff: { link: link7, pos: [0, 0, 0.1] } }\n";

HarnessOptions options() {
  HarnessOptions o;
  o.baseDir = RELACT_CONFIGS_DIR;
  return o;
}

/// Where the end effector is with joint1 turned by `turn` from q0.
Eigen::Vector3d endeffAfterTurn(double turn) {
  Harness probe(std::string(kRobot) + "  objects: []\n", {}, options());
  const relact::Robot& r = *probe.world()->robot();
  const auto& model = r.model();
  auto data = model.createData();
  Eigen::VectorXd q = r.state().q;
  q[0] += turn;
  model.forwardKinematics(q, data);
  return model.framePose(data, model.frameId("endeff")).translation();
}

/// The arm, a 10 cm wall cube where the end effector passes when joint1 has turned 0.5 rad,
/// a ball far away, and `extra` (events).
std::string scene(const std::string& extra = "") {
  const Eigen::Vector3d wall = endeffAfterTurn(0.5);
  char objects[400];
  std::snprintf(objects, sizeof objects,
                "  objects:\n"
                "    - { name: wall, shape: box, size: [0.1, 0.1, 0.1], pos: [%.4f, %.4f, %.4f], "
                "fixed: true }\n"
                "    - { name: ball, shape: sphere, radius: 0.05, pos: [-1, -1, 1], fixed: true }\n",
                wall.x(), wall.y(), wall.z());
  return kRobot + std::string(objects) + extra;
}

/// Joint1 turned by 1.0 rad from q0 (through the wall), or back at q0.
const char* kSwingIntoWall = "(Control qItself){ target=[1.0,-0.4,0,-2.0,0,1.6,0.8] tol=.01 }";
const char* kSwingBack = "(Control qItself){ target=[0,-0.4,0,-2.0,0,1.6,0.8] tol=.01 }";

std::string errorMessage(const Harness& h) {
  const auto f = h.query("(error ContactSensor)");
  return f.empty() ? std::string() : f.front();
}

}  // namespace

TEST_CASE("no contact, no fact: the arm at rest touches nothing") {
  Harness h(scene(), {CONTACTSENSOR_PLUGIN}, options());
  h.fact("(ContactSensor)");
  h.runFor(0.5);
  CHECK(h.isTrue("(running ContactSensor)"));
  CHECK(h.query("(contact ?l ?o)").empty());
}

TEST_CASE("the arm driven into the wall: (contact LINK wall) appears, and goes after") {
  Harness h(scene(), {CONTACTSENSOR_PLUGIN, CONTROL_PLUGIN}, options());
  h.fact("(ContactSensor)");
  h.fact(kSwingIntoWall);
  REQUIRE(h.runUntil("(contact link7 wall)", 3.0));
  CHECK(h.world()->robot()->state().q[0] < 1.0);  // stopped by the wall
  // Still pushing a second later: the contact has held all along, without flickering.
  h.runFor(1.0);
  CHECK(h.isTrue("(contact link7 wall)"));
  int added = 0;
  for (const auto& line : h.timeline()) added += line == "+ (contact link7 wall)";
  CHECK(added == 1);
  CHECK(h.query("(contact ?l ball)").empty());
  h.fact(kSwingBack);
  REQUIRE(h.runUntil("(conv Control qItself)", 5.0));
  CHECK(h.query("(contact ?l ?o)").empty());
}

TEST_CASE("the wall moved away by a scripted event: the contact ends") {
  Harness h(scene("events:\n"
                  "  - { when: \"(contact link7 wall)\", after: 0.5, move: wall, to: [2, 2, 2] }\n"),
            {CONTACTSENSOR_PLUGIN, CONTROL_PLUGIN}, options());
  h.fact("(ContactSensor)");
  h.fact(kSwingIntoWall);
  REQUIRE(h.runUntil("(contact link7 wall)", 3.0));
  h.runFor(0.4);
  CHECK(h.isTrue("(contact link7 wall)"));
  h.runFor(0.2);
  CHECK(h.query("(contact ?l wall)").empty());
}

TEST_CASE("the sensor owns the contact facts it watches: a stale one written by hand goes") {
  Harness h(scene(), {CONTACTSENSOR_PLUGIN}, options());
  h.fact("(contact link1 wall)");
  h.fact("(contact link2 wall)");
  h.fact("(ContactSensor){ links=\"link1\" }");
  h.tick();
  CHECK_FALSE(h.isTrue("(contact link1 wall)"));
  CHECK(h.isTrue("(contact link2 wall)"));  // link2 is not watched
}

TEST_CASE("links= and objects= filter the contacts reported") {
  auto reported = [](const std::string& sensor) {
    Harness h(scene(), {CONTACTSENSOR_PLUGIN, CONTROL_PLUGIN}, options());
    h.fact(sensor);
    h.fact(kSwingIntoWall);
    h.runFor(2.0);
    return h.query("(contact ?l ?o)");
  };
  const std::vector<std::string> wristOnWall{"(contact link7 wall)"};
  CHECK(reported("(ContactSensor){ links=\"link7\" objects=\"wall\" }") == wristOnWall);
  CHECK(reported("(ContactSensor){ links=\"link1 link2\" }").empty());
  CHECK(reported("(ContactSensor){ objects=\"ball\" }").empty());
}

TEST_CASE("removing the sensor's fact removes its contact facts") {
  Harness h(scene(), {CONTACTSENSOR_PLUGIN, CONTROL_PLUGIN}, options());
  h.fact("(ContactSensor)");
  h.fact(kSwingIntoWall);
  REQUIRE(h.runUntil("(contact link7 wall)", 3.0));
  h.fact("(ContactSensor)!");
  h.tick();
  CHECK(h.query("(contact ?l ?o)").empty());
  CHECK(h.query("(ContactSensor)").empty());
}

TEST_CASE("bad parameters are errors naming the parameter") {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"links=\"link7 link9\"", "parameter links names 'link9', which is not a robot link"},
      {"objects=\"wall, table\"", "parameter objects names 'table', which is not a world object"},
      {"links=7", "parameter links must be a string, got 7 (a number)"},
      {"objects=\"\"", "parameter objects names nothing"},
      {"link=\"link7\"", "unknown parameter link=\\\"link7\\\"; did you mean links?"},
  };
  for (const auto& [param, message] : cases) {
    INFO(param);
    Harness h(scene(), {CONTACTSENSOR_PLUGIN}, options());
    h.fact("(ContactSensor){ " + param + " }");
    h.tick();
    CHECK(errorMessage(h).find("ContactSensor: " + message) != std::string::npos);
  }
}

TEST_CASE("a world without a robot is an error") {
  Harness h("kernel: { rate_hz: 100 }\nworld:\n  objects:\n"
            "    - { name: wall, shape: box, size: [0.1, 0.1, 0.1], fixed: true }\n",
            {CONTACTSENSOR_PLUGIN}, options());
  h.fact("(ContactSensor)");
  h.tick();
  CHECK(errorMessage(h).find("the world has no robot") != std::string::npos);
}
