// runTrajectory's suite: a real kernel (relact::testing::Harness) with the 7-DOF arm.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
#include <relact/ActivityException.h>
#include <relact/testing/Harness.h>

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "TrajectoryReader.h"

using relact::testing::Harness;
using relact::testing::HarnessOptions;

namespace {

const char* kQ0 = "[0, -0.4, 0, -2.0, 0, 1.6, 0.8]";

std::string scenario(const std::string& objects = "", const std::string& q0 = kQ0) {
  std::string s =
      "kernel: { rate_hz: 100 }\n"
      "world:\n"
      "  robot:\n"
      "    urdf: robots/arm7.urdf\n"
      "    q0: " +
      q0 +
      "\n"
      "    frames: { endeff: { link: link7, pos: [0, 0, 0.1] } }\n";
  if (!objects.empty()) s += "  objects:\n" + objects;
  return s;
}

HarnessOptions options() {
  HarnessOptions o;
  o.baseDir = RELACT_CONFIGS_DIR;
  return o;
}

std::string header(const relact::Robot& r) {
  std::string s = "# relact trajectory v1\n# joints:";
  for (const auto& j : r.model().jointNames()) s += " " + j;
  return s + "\n";
}

void writeFile(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

/// Joint 1 moves by `delta` rad along a minimum-jerk profile; the other joints stay at q0.
std::string smoothTrajectory(const relact::Robot& r, double delta, double duration, int steps) {
  const Eigen::VectorXd q0 = r.state().q;
  std::string s = header(r);
  for (int i = 0; i <= steps; ++i) {
    const double t = duration * i / steps;
    const double x = static_cast<double>(i) / steps;
    const double shape = x * x * x * (10 - 15 * x + 6 * x * x);
    Eigen::VectorXd q = q0;
    q[0] += delta * shape;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", t);
    s += buf;
    for (Eigen::Index k = 0; k < q.size(); ++k) {
      std::snprintf(buf, sizeof buf, " %.17g", q[k]);
      s += buf;
    }
    s += "\n";
  }
  return s;
}

/// A fixed 10 cm box where the end effector is when joint 1 has turned by `turn` from q0.
std::string wallInPath(double turn) {
  Eigen::Vector3d at;
  {
    Harness probe(scenario(), {RUNTRAJECTORY_PLUGIN}, options());
    const relact::Robot& r = *probe.world()->robot();
    const auto& model = r.model();
    auto data = model.createData();
    Eigen::VectorXd q = r.state().q;
    q[0] += turn;
    model.forwardKinematics(q, data);
    at = model.framePose(data, model.frameId("endeff")).translation();
  }
  char objects[256];
  std::snprintf(objects, sizeof objects,
                "    - { name: wall, shape: box, size: [0.1, 0.1, 0.1], pos: [%.4f, %.4f, %.4f], "
                "fixed: true }\n",
                at.x(), at.y(), at.z());
  return objects;
}

std::string stateMessage(const Harness& h, const std::string& state) {
  auto facts = h.query("(" + state + " runTrajectory)");
  return facts.empty() ? std::string() : facts.front();
}

}  // namespace

TEST_CASE("a missing file is fileerr naming the file") {
  Harness h(scenario(), {RUNTRAJECTORY_PLUGIN}, options());
  h.fact("(runTrajectory){ file=\"nothing_here.dat\" }");
  CHECK(h.runUntil("(fileerr runTrajectory)", 0.2));
  CHECK(stateMessage(h, "fileerr").find("nothing_here.dat") != std::string::npos);
}

TEST_CASE("an empty file is fileerr") {
  Harness h(scenario(), {RUNTRAJECTORY_PLUGIN}, options());
  writeFile(h.outputDir() + "/trajectory.dat", "");
  h.fact("(runTrajectory)");
  CHECK(h.runUntil("(fileerr runTrajectory)", 0.2));
  CHECK(stateMessage(h, "fileerr").find("empty") != std::string::npos);
}

TEST_CASE("a malformed line is fileerr naming the line") {
  Harness h(scenario(), {RUNTRAJECTORY_PLUGIN}, options());
  const relact::Robot& r = *h.world()->robot();
  std::string text = smoothTrajectory(r, 0.1, 1.0, 10);
  // Line 5 is the third data line: replace its second field by a word.
  std::string::size_type pos = 0;
  for (int i = 0; i < 4; ++i) pos = text.find('\n', pos) + 1;
  const auto space = text.find(' ', pos);
  text.insert(space + 1, "oops");
  writeFile(h.outputDir() + "/bad.dat", text);
  h.fact("(runTrajectory){ file=\"bad.dat\" }");
  REQUIRE(h.runUntil("(fileerr runTrajectory)", 0.2));
  const std::string msg = stateMessage(h, "fileerr");
  CHECK(msg.find("bad.dat:5:") != std::string::npos);
  CHECK_FALSE(h.isTrue("(running runTrajectory)"));
}

TEST_CASE("a non-increasing time is fileerr naming the line") {
  Harness h(scenario(), {RUNTRAJECTORY_PLUGIN}, options());
  const relact::Robot& r = *h.world()->robot();
  std::string text = header(r) +
                     "0 0 -0.4 0 -2 0 1.6 0.8\n0.5 0 -0.4 0 -2 0 1.6 0.8\n"
                     "0.5 0 -0.4 0 -2 0 1.6 0.8\n";
  writeFile(h.outputDir() + "/trajectory.dat", text);
  h.fact("(runTrajectory)");
  REQUIRE(h.runUntil("(fileerr runTrajectory)", 0.2));
  CHECK(stateMessage(h, "fileerr").find("trajectory.dat:5:") != std::string::npos);
}

TEST_CASE("a file for another robot is fileerr: wrong dimension") {
  Harness h(scenario(), {RUNTRAJECTORY_PLUGIN}, options());
  writeFile(h.outputDir() + "/trajectory.dat",
            "# relact trajectory v1\n# joints: joint1 joint2\n0 0 0\n1 0.1 0.1\n");
  h.fact("(runTrajectory)");
  REQUIRE(h.runUntil("(fileerr runTrajectory)", 0.2));
  CHECK(stateMessage(h, "fileerr").find("wrong dimension") != std::string::npos);

  // Right header, but a data line with one joint missing.
  Harness h2(scenario(), {RUNTRAJECTORY_PLUGIN}, options());
  std::string text =
      header(*h2.world()->robot()) + "0 0 -0.4 0 -2 0 1.6 0.8\n1 0 -0.4 0 -2 0 1.6\n";
  writeFile(h2.outputDir() + "/trajectory.dat", text);
  h2.fact("(runTrajectory)");
  REQUIRE(h2.runUntil("(fileerr runTrajectory)", 0.2));
  const std::string msg = stateMessage(h2, "fileerr");
  CHECK(msg.find("trajectory.dat:4:") != std::string::npos);
  CHECK(msg.find("wrong dimension") != std::string::npos);
}

TEST_CASE("invalid parameters are errors") {
  Harness h(scenario(), {RUNTRAJECTORY_PLUGIN}, options());
  h.fact("(runTrajectory a){ track_tol=-1 }");
  h.fact("(runTrajectory b){ backoff=\"far\" }");
  h.tick(2);
  const auto a = h.query("(error runTrajectory a)");
  const auto b = h.query("(error runTrajectory b)");
  REQUIRE(a.size() == 1);
  REQUIRE(b.size() == 1);
  CHECK(a.front().find("track_tol") != std::string::npos);
  CHECK(b.front().find("backoff") != std::string::npos);
}

TEST_CASE("a trajectory that starts elsewhere is moveerr") {
  Harness h(scenario(), {RUNTRAJECTORY_PLUGIN}, options());
  const relact::Robot& r = *h.world()->robot();
  writeFile(h.outputDir() + "/trajectory.dat",
            header(r) + "0 0.3 -0.4 0 -2 0 1.6 0.8\n1 0.4 -0.4 0 -2 0 1.6 0.8\n");
  h.fact("(runTrajectory)");
  REQUIRE(h.runUntil("(moveerr runTrajectory)", 0.2));
  CHECK(stateMessage(h, "moveerr").find("joint1") != std::string::npos);
}

TEST_CASE("a short smooth trajectory converges with the robot near its end") {
  Harness h(scenario(), {RUNTRAJECTORY_PLUGIN}, options());
  relact::Robot& r = *h.world()->robot();
  const Eigen::VectorXd q0 = r.state().q;
  writeFile(h.outputDir() + "/trajectory.dat", smoothTrajectory(r, 0.8, 2.0, 50));
  h.fact("(runTrajectory)");
  h.tick();
  CHECK(h.isTrue("(running runTrajectory)"));
  h.runFor(1.0);
  CHECK_FALSE(h.isTrue("(conv runTrajectory)"));  // the file lasts 2 s
  REQUIRE(h.runUntil("(conv runTrajectory)", 3.0));
  CHECK(h.time() >= 2.0);
  Eigen::VectorXd qEnd = q0;
  qEnd[0] += 0.8;
  CHECK((r.state().q - qEnd).cwiseAbs().maxCoeff() < 0.05);
  // Converging does not end the activity: it keeps holding the last row.
  h.runFor(0.5);
  CHECK(h.isTrue("(conv runTrajectory)"));
  CHECK((r.state().q - qEnd).cwiseAbs().maxCoeff() < 0.05);
}

TEST_CASE("Ctrl+C: the arm stops where it is and runTrajectory stays aborted") {
  Harness h(scenario(), {RUNTRAJECTORY_PLUGIN}, options());
  relact::Robot& r = *h.world()->robot();
  writeFile(h.outputDir() + "/trajectory.dat", smoothTrajectory(r, 0.8, 2.0, 50));
  h.fact("(runTrajectory)");
  h.runFor(1.0);
  h.interrupt();
  h.tick();
  CHECK(h.isTrue("(abort runTrajectory)"));
  const Eigen::VectorXd stopped = r.state().q;
  h.runFor(2.5);  // past the file's end
  CHECK(h.isTrue("(abort runTrajectory)"));
  CHECK_FALSE(h.isTrue("(conv runTrajectory)"));
  CHECK((r.state().q - stopped).cwiseAbs().maxCoeff() < 0.05);
}

TEST_CASE("a fixed box in the way is moveerr") {
  Harness h(scenario(wallInPath(0.6)), {RUNTRAJECTORY_PLUGIN}, options());
  relact::Robot& r = *h.world()->robot();
  writeFile(h.outputDir() + "/trajectory.dat", smoothTrajectory(r, 1.2, 2.0, 50));
  h.fact("(runTrajectory)");
  REQUIRE(h.runUntil("(moveerr runTrajectory)", 4.0));
  CHECK_FALSE(h.isTrue("(conv runTrajectory)"));
  INFO(stateMessage(h, "moveerr"));
  CHECK(stateMessage(h, "moveerr").find("tracking error") != std::string::npos);
  // It names what is in the way: a link of the arm, the box and the depth.
  CHECK(stateMessage(h, "moveerr").find(" touches wall (") != std::string::npos);
  CHECK(stateMessage(h, "moveerr").find("mm deep)") != std::string::npos);
  CHECK(stateMessage(h, "moveerr").find("link") != std::string::npos);
  // It backed off along its path: the driver holds an earlier point of the motion, away from
  // the box, and the arm settles there after the activity is gone.
  const Eigen::VectorXd held = r.reference().first;
  const double q1AtError = r.state().q[0];
  h.fact("(runTrajectory)!");
  h.runFor(1.0);
  CHECK(held[0] < q1AtError);
  CHECK((r.state().q - held).cwiseAbs().maxCoeff() < 0.05);
}

TEST_CASE("an end the arm cannot reach within settle_time is moveerr, not before") {
  // Joint 1 starts 0.25 rad short of its upper limit and the last row puts it 8 cm past it,
  // where the joint stop holds it: the tracking error stays below track_tol, and the end is
  // never reached within start_tol.
  Harness h(scenario("", "[2.72, -0.4, 0, -2.0, 0, 1.6, 0.8]"), {RUNTRAJECTORY_PLUGIN},
            options());
  relact::Robot& r = *h.world()->robot();
  const double limit = r.model().upperLimits()[0];
  REQUIRE(limit - r.state().q[0] == doctest::Approx(0.25).epsilon(0.05));
  writeFile(h.outputDir() + "/trajectory.dat",
            smoothTrajectory(r, limit + 0.08 - r.state().q[0], 2.0, 50));
  h.fact("(runTrajectory){ settle_time=1 }");
  h.tick();
  REQUIRE(h.isTrue("(running runTrajectory)"));
  h.runFor(2.0 + 0.9);  // the end of the file, and most of settle_time
  CHECK(h.isTrue("(running runTrajectory)"));
  REQUIRE(h.runUntil("(moveerr runTrajectory)", 0.3));
  CHECK(h.time() >= 2.0 + 1.0);
  const std::string msg = stateMessage(h, "moveerr");
  INFO(msg);
  CHECK(msg.find("joint joint1 still") != std::string::npos);
  CHECK(msg.find("1 s after it") != std::string::npos);
  CHECK(msg.find("tracking error") == std::string::npos);
  CHECK_FALSE(h.isTrue("(conv runTrajectory)"));
  CHECK(r.state().q[0] == doctest::Approx(limit).epsilon(0.005));
}

TEST_CASE("the reader interpolates between rows and holds the last row") {
  const std::string path =
      (std::filesystem::temp_directory_path() / "relact_runTrajectory_reader_test.dat").string();
  writeFile(path, "# relact trajectory v1\n# joints: a b\n# a comment\n\n0 0 0\n1 1 2\n3 1 2\n");
  auto traj = relact::runtrajectory::readTrajectory(path, {"a", "b"});
  std::remove(path.c_str());
  REQUIRE(traj.t.size() == 3);
  Eigen::VectorXd q, v;
  traj.sample(0.5, q, v);
  CHECK(q[0] == doctest::Approx(0.5));
  CHECK(q[1] == doctest::Approx(1.0));
  CHECK(v[0] > 0);
  traj.sample(5.0, q, v);
  CHECK(q[1] == doctest::Approx(2.0));
  CHECK(v.norm() == 0.0);
  CHECK_THROWS_AS(relact::runtrajectory::readTrajectory(path, {"a", "b"}), relact::FileException);
}

TEST_CASE("a misspelt or mistyped parameter is an error naming the key, the type and the value") {
  Harness h(scenario(), {RUNTRAJECTORY_PLUGIN}, options());
  CHECK(h.startError("(runTrajectory){ files=\"a.dat\" }")
            .find("runTrajectory: unknown parameter files=\"a.dat\"; did you mean file?") == 0);
  CHECK(h.startError("(runTrajectory){ file=5 }") ==
        "runTrajectory: parameter file must be a string, got 5 (a number)");
  CHECK(h.startError("(runTrajectory){ track_tol=\"0.1\" }") ==
        "runTrajectory: parameter track_tol must be a number, got \"0.1\" (a string)");
}
