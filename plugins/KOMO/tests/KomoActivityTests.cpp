// The KOMO activity through the SDK harness (a real kernel, lockstep, the 7-DOF arm in the
// reference experiment's scene): states, the trajectory file it writes, and stopping it by
// removing its fact. The solver itself is tested on its own in KomoSolverTests.cpp.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
#include <relact/testing/Harness.h>

#include <Eigen/Core>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using relact::testing::Harness;
using relact::testing::HarnessOptions;
namespace fs = std::filesystem;

namespace {

/// configs/experiment's scene (its table clears the arm's base), `kernel` settings on top.
std::string scenario(const std::string& kernel = "{ rate_hz: 100 }") {
  return "kernel: " + kernel +
         "\n"
         "world:\n"
         "  robot:\n"
         "    urdf: robots/arm7.urdf\n"
         "    q0: [0, -0.4, 0, -2.0, 0, 1.6, 0.8]\n"
         "    frames: { endeff: { link: link7, pos: [0, 0, 0.1] } }\n"
         "  objects:\n"
         "    - { name: table,    shape: box,    size: [0.8, 0.8, 0.05], pos: [0.7, 0, 0.0], "
         "fixed: true }\n"
         "    - { name: objA,     shape: sphere, radius: 0.03, pos: [0.55, 0.25, 0.055] }\n"
         "    - { name: obstacle, shape: box,    size: [0.05, 0.3, 0.3], pos: [0.5, 0, 0.175], "
         "fixed: true }\n";
}

HarnessOptions options() {
  HarnessOptions o;
  o.baseDir = RELACT_CONFIGS_DIR;
  return o;
}

std::string stateFact(const Harness& h, const std::string& state) {
  const auto f = h.query("(" + state + " KOMO)");
  return f.empty() ? std::string() : f.front();
}

/// The data rows of a trajectory file (docs/trajectory-format.md): t q1 ... qn per column.
Eigen::MatrixXd readRows(const std::string& path, std::vector<std::string>* joints) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in, "cannot read " << path);
  std::string line;
  REQUIRE(std::getline(in, line));
  CHECK(line == "# relact trajectory v1");
  REQUIRE(std::getline(in, line));
  std::istringstream header(line.substr(std::string("# joints:").size()));
  for (std::string j; header >> j;) joints->push_back(j);
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    rows.emplace_back();
    for (double x; fields >> x;) rows.back().push_back(x);
    REQUIRE(rows.back().size() == joints->size() + 1);
  }
  Eigen::MatrixXd m(joints->size() + 1, rows.size());
  for (std::size_t c = 0; c < rows.size(); ++c)
    for (std::size_t r = 0; r < rows[c].size(); ++r)
      m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = rows[c][r];
  return m;
}

Eigen::Vector3d endeffAt(const relact::Robot& r, const Eigen::VectorXd& q) {
  const auto& m = r.model();
  auto d = m.createData();
  m.forwardKinematics(q, d);
  return m.framePose(d, m.frameId("endeff")).translation();
}

}  // namespace

TEST_CASE("reach_objA.yaml: conv KOMO, and the file starts where the robot is, ends over objA") {
  Harness h(scenario(), {KOMO_PLUGIN}, options());
  relact::Robot& r = *h.world()->robot();
  // Not at q0: the plan must start from the robot's current configuration.
  Eigen::VectorXd moved = r.state().q;
  moved[0] += 0.3;
  r.setReference(moved, Eigen::VectorXd());
  h.runFor(1.5);
  h.fact("(KOMO){ specs=\"komo/reach_objA.yaml\" }");
  h.tick();
  const Eigen::VectorXd start = r.state().q;
  const Eigen::Vector3d objA = h.world()->object("objA")->pose.translation();
  REQUIRE(h.runUntil("(conv KOMO)", 1.0));
  CHECK_FALSE(h.isTrue("(running KOMO)"));

  const std::string path = h.outputDir() + "/trajectory.dat";
  REQUIRE(fs::exists(path));
  std::vector<std::string> joints;
  const Eigen::MatrixXd rows = readRows(path, &joints);
  CHECK(joints == r.model().jointNames());
  CHECK(rows.cols() == 101);                   // T + 1 rows
  CHECK(rows(0, rows.cols() - 1) == doctest::Approx(4.0));  // duration
  const Eigen::VectorXd first = rows.col(0).tail(7);
  CHECK((first - start).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(std::abs(first[0] - moved[0]) < 0.01);
  const Eigen::VectorXd last = rows.col(rows.cols() - 1).tail(7);
  const Eigen::Vector3d goal = objA + Eigen::Vector3d(0, 0, 0.05);
  CHECK((endeffAt(r, last) - goal).norm() <= 0.011);  // tolerance 0.01 in the specs

  h.fact("(KOMO)!");
  h.tick();
  CHECK(h.query("(conv KOMO)").empty());
}

TEST_CASE("broken.yaml: fileerr KOMO whose message names the file, the line and the key") {
  Harness h(scenario(), {KOMO_PLUGIN}, options());
  h.fact("(KOMO){ specs=\"komo/broken.yaml\" }");
  REQUIRE(h.runUntil("(fileerr KOMO)", 1.0));
  const std::string msg = stateFact(h, "fileerr");
  CHECK(msg.find("broken.yaml:3") != std::string::npos);
  CHECK(msg.find("T must be an integer") != std::string::npos);
  CHECK_FALSE(fs::exists(h.outputDir() + "/trajectory.dat"));
}

TEST_CASE("no specs parameter, or a specs file that is not there: fileerr KOMO saying which") {
  Harness h(scenario(), {KOMO_PLUGIN}, options());
  h.fact("(KOMO)");
  h.fact("(KOMO other){ specs=\"komo/no_such_specs.yaml\" }");
  REQUIRE(h.runUntil("(fileerr KOMO other)", 1.0));
  REQUIRE(h.runUntil("(fileerr KOMO)", 1.0));
  CHECK(stateFact(h, "fileerr").find("KOMO: parameter specs=") != std::string::npos);
  CHECK(stateFact(h, "fileerr").find("missing") != std::string::npos);
  const auto other = h.query("(fileerr KOMO other)");
  REQUIRE(other.size() == 1);
  CHECK(other.front().find("no_such_specs.yaml") != std::string::npos);
}

TEST_CASE("a specs parameter that is not a string, or a misspelt key: fileerr KOMO saying so") {
  Harness h(scenario(), {KOMO_PLUGIN}, options());
  h.fact("(KOMO){ specs=5 }");
  h.fact("(KOMO typo){ spec=\"komo/reach_objA.yaml\" }");
  REQUIRE(h.runUntil("(fileerr KOMO)", 1.0));
  REQUIRE(h.runUntil("(fileerr KOMO typo)", 1.0));
  CHECK(stateFact(h, "fileerr").find("KOMO: parameter specs must be a string, got 5 (a number)") !=
        std::string::npos);
  const auto typo = h.query("(fileerr KOMO typo)");
  REQUIRE(typo.size() == 1);
  CHECK(typo.front().find("unknown parameter spec=") != std::string::npos);
  CHECK(typo.front().find("did you mean specs?") != std::string::npos);
}

TEST_CASE("unreachable.yaml: error KOMO, and no trajectory is written") {
  // The failing solve runs to its iteration limit: over the default worker_wait (5 s) under
  // ASan, after which simulated time would run on without it.
  Harness h(scenario("{ rate_hz: 100, worker_wait: 120 }"), {KOMO_PLUGIN}, options());
  h.fact("(KOMO){ specs=\"komo/unreachable.yaml\" }");
  REQUIRE(h.runUntil("(error KOMO)", 1.0));
  INFO(stateFact(h, "error"));
  CHECK(stateFact(h, "error").find("KOMO: target missed") != std::string::npos);
  CHECK_FALSE(h.isTrue("(conv KOMO)"));
  CHECK_FALSE(fs::exists(h.outputDir() + "/trajectory.dat"));
}

TEST_CASE("removing the fact while KOMO solves stops the worker; the state fact goes") {
  // worker_wait 0: ticks go on while the worker solves, so the fact can be removed mid-solve.
  Harness h(scenario("{ rate_hz: 100, worker_wait: 0 }"), {KOMO_PLUGIN}, options());
  h.fact("(KOMO){ specs=\"experiment/komo_slow.yaml\" }");  // T = 3000: seconds of solving
  h.tick(3);
  REQUIRE(h.isTrue("(running KOMO)"));
  h.fact("(KOMO)!");
  h.tick();
  CHECK(h.facts().empty());
  // The kernel waited for the worker and destroyed the activity: nothing was left behind.
  for (const auto& line : h.log()) CHECK(line.find("did not stop") == std::string::npos);
  h.runFor(0.5);
  CHECK(h.facts().empty());
  CHECK_FALSE(fs::exists(h.outputDir() + "/trajectory.dat"));
}
