// Control's suite: a real kernel (relact::testing::Harness) with the 7-DOF arm.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
#include <relact/testing/Harness.h>

#include <Eigen/Core>
#include <string>

using relact::testing::Harness;
using relact::testing::HarnessOptions;

namespace {

std::string scenario(const std::string& objects) {
  return "kernel: { rate_hz: 100 }\n"
         "world:\n"
         "  robot:\n"
         "    urdf: robots/arm7.urdf\n"
         "    q0: [0, -0.4, 0, -2.0, 0, 1.6, 0.8]\n"
         "    frames: { endeff: { link: link7, pos: [0, 0, 0.1] } }\n"
         "  objects:\n" +
         objects;
}

// A small marker out of the arm's way and a fixed box around a point the arm could reach.
const std::string kObjects =
    "    - { name: marker, shape: sphere, radius: 0.01, pos: [0.5, 0.2, 0.2], fixed: true }\n"
    "    - { name: block,  shape: box, size: [0.2, 0.2, 0.2], pos: [0.5, -0.3, 0.3], fixed: true "
    "}\n";

HarnessOptions options() {
  HarnessOptions o;
  o.baseDir = RELACT_CONFIGS_DIR;
  return o;
}

Eigen::Vector3d framePosition(const relact::Robot& r, const std::string& frame) {
  const auto& m = r.model();
  auto d = m.createData();
  m.forwardKinematics(r.state().q, d);
  return m.framePose(d, m.frameId(frame)).translation();
}

std::string stateFact(const Harness& h, const std::string& pattern) {
  auto f = h.query(pattern);
  return f.empty() ? std::string() : f.front();
}

}  // namespace

TEST_CASE("pos: the end effector converges to a reachable point above an object and holds it") {
  Harness h(scenario(kObjects), {CONTROL_PLUGIN}, options());
  relact::Robot& r = *h.world()->robot();
  const Eigen::Vector3d goal(0.5, 0.2, 0.35);  // 15 cm above the marker
  const double start = (framePosition(r, "endeff") - goal).norm();
  REQUIRE(start > 0.2);
  h.fact("(Control pos endeff marker){ tol=.01 offset=[0,0,0.15] PD=[1,1,1,10] }");
  h.tick();
  CHECK(h.isTrue("(running Control pos endeff marker)"));
  REQUIRE(h.runUntil("(conv Control pos endeff marker)", 5.0));
  CHECK((framePosition(r, "endeff") - goal).norm() <= 0.01);
  // Converging does not end the activity: it stays there.
  h.runFor(1.0);
  CHECK(h.isTrue("(conv Control pos endeff marker)"));
  CHECK((framePosition(r, "endeff") - goal).norm() <= 0.02);
  h.fact("(Control pos endeff marker)!");
  h.tick();
  CHECK(h.query("(conv Control ?a ?b ?c)").empty());
}

TEST_CASE("pos: a point given as target=[x,y,z]") {
  Harness h(scenario(kObjects), {CONTROL_PLUGIN}, options());
  relact::Robot& r = *h.world()->robot();
  h.fact("(Control pos endeff){ target=[0.3,0.3,0.5] tol=.01 }");
  REQUIRE(h.runUntil("(conv Control pos endeff)", 5.0));
  CHECK((framePosition(r, "endeff") - Eigen::Vector3d(0.3, 0.3, 0.5)).norm() <= 0.01);
}

TEST_CASE("pos: the centre of a fixed box is blocked: moveerr") {
  Harness h(scenario(kObjects), {CONTROL_PLUGIN}, options());
  h.fact("(Control pos endeff block){ tol=.01 }");
  REQUIRE(h.runUntil("(moveerr Control pos endeff block)", 8.0));
  CHECK(stateFact(h, "(moveerr Control pos endeff block)").find("cannot progress") !=
        std::string::npos);
  // It says what blocks it: a link touching the box, and how deep.
  CHECK(stateFact(h, "(moveerr Control pos endeff block)").find(" touches block (") !=
        std::string::npos);
  CHECK_FALSE(h.isTrue("(conv Control pos endeff block)"));
}

TEST_CASE("pos: a target inside a fixed object is warned about at configure time") {
  Harness h(scenario(kObjects), {CONTROL_PLUGIN}, options());
  h.fact("(Control pos endeff block){ tol=.01 }");
  h.tick();
  auto warned = [&h](const std::string& what) {
    for (const std::string& line : h.log())
      if (line.find(what) != std::string::npos) return true;
    return false;
  };
  CHECK(warned("lies 100 mm inside fixed object 'block'"));
  // Above the marker, or 5 cm above the box's top: no warning.
  Harness clear(scenario(kObjects), {CONTROL_PLUGIN}, options());
  clear.fact("(Control pos endeff block){ tol=.01 offset=[0,0,0.15] }");
  clear.tick();
  for (const std::string& line : clear.log())
    CHECK(line.find("inside fixed object") == std::string::npos);
}

TEST_CASE("pos: a frame inside its own link's collision body is warned about at configure time") {
  // link7's collision cylinder has radius 5 cm and ends 4.5 cm along the link: a frame 2 cm
  // along it is 5 cm deep in it; endeff (10 cm along) is clear of it.
  std::string inside = scenario(kObjects);
  const std::string frames = "frames: { endeff: { link: link7, pos: [0, 0, 0.1] } }";
  REQUIRE(inside.find(frames) != std::string::npos);
  inside.replace(inside.find(frames), frames.size(),
                 "frames: { endeff: { link: link7, pos: [0, 0, 0.1] }, flange: { link: link7, "
                 "pos: [0, 0, 0.02] } }");
  auto warned = [](const Harness& h) {
    for (const std::string& line : h.log())
      if (line.find("inside the collision body of its own link 'link7'") != std::string::npos)
        return true;
    return false;
  };
  Harness h(inside, {CONTROL_PLUGIN}, options());
  h.fact("(Control pos flange marker){ tol=.01 offset=[0,0,0.15] }");
  h.tick();
  CHECK(warned(h));
  Harness clear(inside, {CONTROL_PLUGIN}, options());
  clear.fact("(Control pos endeff marker){ tol=.01 offset=[0,0,0.15] }");
  clear.tick();
  CHECK_FALSE(warned(clear));
}

TEST_CASE("pos: the same point without the box is reached") {
  Harness h(
      scenario(
          "    - { name: far, shape: sphere, radius: 0.01, pos: [2, 2, 0.01], fixed: true }\n"),
      {CONTROL_PLUGIN}, options());
  relact::Robot& r = *h.world()->robot();
  h.fact("(Control pos endeff){ target=[0.5,-0.3,0.3] tol=.01 }");
  REQUIRE(h.runUntil("(conv Control pos endeff)", 5.0));
  CHECK((framePosition(r, "endeff") - Eigen::Vector3d(0.5, -0.3, 0.3)).norm() <= 0.01);
}

TEST_CASE("pos: a point out of reach is moveerr") {
  Harness h(scenario(kObjects), {CONTROL_PLUGIN}, options());
  h.fact("(Control pos endeff){ target=[3,0,0.5] }");
  CHECK(h.runUntil("(moveerr Control pos endeff)", 8.0));
}

TEST_CASE("qItself: joint-space target") {
  Harness h(scenario(kObjects), {CONTROL_PLUGIN}, options());
  relact::Robot& r = *h.world()->robot();
  Eigen::VectorXd target(7);
  target << 0.5, -0.2, 0.1, -1.5, 0.2, 1.2, 0.3;
  h.fact("(Control qItself){ target=[0.5,-0.2,0.1,-1.5,0.2,1.2,0.3] tol=.01 }");
  REQUIRE(h.runUntil("(conv Control qItself)", 6.0));
  CHECK((r.state().q - target).cwiseAbs().maxCoeff() <= 0.01);
}

TEST_CASE("Ctrl+C: the arm stops where it is and the controller stays aborted") {
  Harness h(scenario(kObjects), {CONTROL_PLUGIN}, options());
  relact::Robot& r = *h.world()->robot();
  const Eigen::VectorXd q0 = r.state().q;
  h.fact("(Control qItself){ target=[0.5,-0.2,0.1,-1.5,0.2,1.2,0.3] tol=.01 }");
  h.runFor(0.3);
  REQUIRE(h.isTrue("(running Control qItself)"));
  const double moved = (r.state().q - q0).cwiseAbs().maxCoeff();
  h.interrupt();
  h.tick();
  CHECK(h.isTrue("(abort Control qItself)"));
  const Eigen::VectorXd stopped = r.state().q;
  h.runFor(3.0);  // long enough to have converged, had it gone on
  CHECK(h.isTrue("(abort Control qItself)"));
  CHECK_FALSE(h.isTrue("(conv Control qItself)"));
  CHECK(moved > 0.05);
  CHECK((r.state().q - stopped).cwiseAbs().maxCoeff() < 0.05);
}

TEST_CASE("a simulation that diverges stops with (error world); the kernel goes on") {
  // The arm starts 8 cm inside a wall (the world warns) and is driven on into it: the contact
  // throws it about until it hits its joint stop at speed and the state becomes NaN.
  Harness h(scenario("    - { name: wall, shape: box, size: [0.1, 0.3, 0.6], "
                     "pos: [0.1863, 0.1274, 0.5545], rpy: [0, 0, 0.3], fixed: true }\n"),
            {CONTROL_PLUGIN}, options());
  h.fact("(Control qItself){ target=[1.2,-0.4,0,-2.0,0,1.6,0.8] tol=.01 }");
  REQUIRE(h.runUntil("(error world)", 2.0));
  CHECK(stateFact(h, "(error world)").find("the simulation failed") != std::string::npos);
  const double failedAt = h.time();
  h.fact("(still here)");
  h.runFor(0.1);
  CHECK(h.isTrue("(still here)"));
  CHECK(h.time() > failedAt);
}

TEST_CASE("invalid facts are errors with a message") {
  Harness h(scenario(kObjects), {CONTROL_PLUGIN}, options());
  h.fact("(Control pos endeff nothing)");
  h.fact("(Control pos nosuchframe marker)");
  h.fact("(Control qItself){ target=[1,2] }");
  h.fact("(Control dance)");
  h.tick(2);
  CHECK(stateFact(h, "(error Control pos endeff nothing)").find("no object 'nothing'") !=
        std::string::npos);
  CHECK(stateFact(h, "(error Control pos nosuchframe marker)").find("no frame") !=
        std::string::npos);
  CHECK(stateFact(h, "(error Control qItself)").find("7 numbers") != std::string::npos);
  CHECK(stateFact(h, "(error Control dance)").find("unknown task") != std::string::npos);
}

TEST_CASE("a misspelt or mistyped parameter is an error naming the key, the type and the value") {
  Harness h(scenario(kObjects), {CONTROL_PLUGIN}, options());
  CHECK(h.startError("(Control pos endeff marker){ tool=0.01 }")
            .find("Control: unknown parameter tool=0.01; did you mean tol?") == 0);
  CHECK(h.startError("(Control pos endeff marker){ PD=\"fast\" }") ==
        "Control: parameter PD must be an array of numbers, got \"fast\" (a string)");
  CHECK(h.startError("(Control pos endeff marker){ tol=[0.01] }") ==
        "Control: parameter tol must be a number, got [0.01] (an array)");
}
