// The reference experiment end to end (SPEC §9): `relact run configs/experiment/X.yaml` as a
// child process; the exit code and the facts of its --events JSONL, in order.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
#include <signal.h>
#include <stdlib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "Subprocess.h"

namespace fs = std::filesystem;
using relact::test::readFile;
using relact::test::runRelact;
using relact::test::Subprocess;
using relact::test::waitForText;

namespace {

/// RELACT_ISOLATE=all (the suite's second ctest run): every activity in a worker process.
std::vector<std::string> withIsolation(std::vector<std::string> args) {
  const char* isolate = getenv("RELACT_ISOLATE");
  if (isolate && std::string(isolate) == "all") args.push_back("--isolate-all");
  return args;
}

struct Event {
  double t = 0;
  std::string op;     ///< "add" or "del"
  std::string fact;   ///< as printed, with parameters
  std::string tuple;  ///< the fact without its parameters: "(conv KOMO)"
};

/// The value of a JSON string field, unescaping \" and \\ (enough for the kernel's lines).
std::string jsonString(const std::string& line, const std::string& key) {
  const std::string tag = "\"" + key + "\": \"";
  auto pos = line.find(tag);
  if (pos == std::string::npos) return {};
  std::string out;
  for (pos += tag.size(); pos < line.size() && line[pos] != '"'; ++pos) {
    if (line[pos] == '\\' && pos + 1 < line.size()) ++pos;
    out += line[pos];
  }
  return out;
}

std::vector<Event> readEvents(const std::string& path) {
  std::vector<Event> out;
  std::istringstream in(readFile(path));
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    Event e;
    const auto t = line.find("\"t\": ");
    REQUIRE_MESSAGE(t != std::string::npos, "no t in " << line);
    e.t = std::stod(line.substr(t + 5));
    e.op = jsonString(line, "op");
    e.fact = jsonString(line, "fact");
    e.tuple = e.fact.substr(0, e.fact.find(')') + 1);
    out.push_back(e);
  }
  return out;
}

struct Run {
  int exitCode = -1;
  std::string out, err;
  std::vector<Event> events;
  fs::path outDir;

  /// Added facts, in order.
  std::vector<std::string> added() const {
    std::vector<std::string> v;
    for (const auto& e : events)
      if (e.op == "add") v.push_back(e.tuple);
    return v;
  }
  int count(const std::string& tuple) const {
    int n = 0;
    for (const auto& a : added()) n += a == tuple;
    return n;
  }
  const Event* firstAdd(const std::string& tuple) const {
    for (const auto& e : events)
      if (e.op == "add" && e.tuple == tuple) return &e;
    return nullptr;
  }
};

Run run(const std::string& variant) {
  std::string tmpl = (fs::temp_directory_path() / "relact-experiment-XXXXXX").string();
  REQUIRE(mkdtemp(tmpl.data()) != nullptr);
  Run r;
  r.outDir = tmpl;
  const std::string events = (r.outDir / "events.jsonl").string();
  auto p = runRelact(withIsolation({"run", std::string(EXPERIMENT_DIR) + "/" + variant + ".yaml",
                                    "--out", r.outDir.string(), "--events", events, "--quiet"}));
  r.exitCode = p.exitCode;
  r.out = p.out;
  r.err = p.err;
  r.events = readEvents(events);
  double last = 0;
  for (const auto& e : r.events) {
    CHECK(e.t >= last);  // simulation time never goes back
    last = e.t;
  }
  return r;
}

/// True when `expected` appears in `added` in this order (other facts may come between).
bool inOrder(const std::vector<std::string>& added, const std::vector<std::string>& expected) {
  std::size_t k = 0;
  for (const auto& a : added)
    if (k < expected.size() && a == expected[k]) ++k;
  return k == expected.size();
}

std::string show(const Run& r) {
  std::string s = "exit " + std::to_string(r.exitCode) + "\n" + r.err + "\nadded:";
  for (const auto& a : r.added()) s += "\n  " + a;
  return s;
}

}  // namespace

TEST_CASE("normal: KOMO plans around the obstacle, runTrajectory executes the plan") {
  Run r = run("normal");
  INFO(show(r));
  CHECK(r.exitCode == 0);
  CHECK(inOrder(r.added(), {"(running KOMO)", "(conv KOMO)", "(runTrajectory)",
                            "(running runTrajectory)", "(conv runTrajectory)"}));
  CHECK(r.count("(conv KOMO)") == 1);
  CHECK(r.count("(moveerr runTrajectory)") == 0);
  CHECK(r.count("(fileerr runTrajectory)") == 0);
  CHECK(fs::exists(r.outDir / "trajectory.dat"));
  // The plan lasts 4 s (reach_objA.yaml): runTrajectory follows its timing.
  REQUIRE(r.firstAdd("(conv runTrajectory)"));
  REQUIRE(r.firstAdd("(running runTrajectory)"));
  CHECK(r.firstAdd("(conv runTrajectory)")->t - r.firstAdd("(running runTrajectory)")->t >=
        doctest::Approx(4.0).epsilon(0.01));
}

TEST_CASE("broken specs: fileerr KOMO naming the file, exit 1") {
  Run r = run("broken_specs");
  INFO(show(r));
  CHECK(r.exitCode == 1);
  CHECK(inOrder(r.added(), {"(running KOMO)", "(fileerr KOMO)"}));
  CHECK(r.count("(conv KOMO)") == 0);
  CHECK(r.count("(runTrajectory)") == 0);
  const Event* e = r.firstAdd("(fileerr KOMO)");
  REQUIRE(e);
  CHECK(e->fact.find("broken.yaml:3") != std::string::npos);
  CHECK(e->fact.find(": T must be an integer") != std::string::npos);
  CHECK_FALSE(fs::exists(r.outDir / "trajectory.dat"));
}

TEST_CASE("unreachable target: error KOMO, no trajectory, exit 1") {
  Run r = run("unreachable");
  INFO(show(r));
  CHECK(r.exitCode == 1);
  CHECK(inOrder(r.added(), {"(running KOMO)", "(error KOMO)"}));
  CHECK(r.count("(conv KOMO)") == 0);
  CHECK(r.count("(runTrajectory)") == 0);
  CHECK_FALSE(fs::exists(r.outDir / "trajectory.dat"));
}

TEST_CASE("missing trajectory: fileerr runTrajectory, a plan, then success") {
  Run r = run("missing_trajectory");
  INFO(show(r));
  CHECK(r.exitCode == 0);
  CHECK(inOrder(r.added(), {"(fileerr runTrajectory)", "(running KOMO)", "(conv KOMO)",
                            "(running runTrajectory)", "(conv runTrajectory)"}));
  CHECK(r.count("(fileerr runTrajectory)") == 1);
  const Event* e = r.firstAdd("(fileerr runTrajectory)");
  REQUIRE(e);
  CHECK(e->fact.find("not_planned_yet.dat") != std::string::npos);
}

TEST_CASE("obstacle moved into the path: moveerr, replan from where the robot stands, success") {
  Run r = run("obstacle");
  INFO(show(r));
  CHECK(r.exitCode == 0);
  CHECK(inOrder(r.added(), {"(conv KOMO)", "(running runTrajectory)", "(moveerr runTrajectory)",
                            "(conv Timer settle)", "(running KOMO)", "(conv KOMO)",
                            "(running runTrajectory)", "(conv runTrajectory)"}));
  CHECK(r.count("(conv KOMO)") == 2);
  CHECK(r.count("(moveerr runTrajectory)") == 1);
  // The move error came from tracking, after the scripted move 0.5 s into the motion.
  const Event* run1 = r.firstAdd("(running runTrajectory)");
  const Event* err = r.firstAdd("(moveerr runTrajectory)");
  REQUIRE(run1);
  REQUIRE(err);
  CHECK(err->t > run1->t + 0.5);
  CHECK(err->fact.find("tracking error") != std::string::npos);
  // The second plan started where the robot stood (KOMO overwrote trajectory.dat), not at the
  // scenario's q0 = [0, -0.4, 0, -2.0, 0, 1.6, 0.8] where the first plan started.
  std::istringstream in(readFile((r.outDir / "trajectory.dat").string()));
  std::string line;
  while (std::getline(in, line) && (line.empty() || line[0] == '#')) {
  }
  std::istringstream row(line);
  double t = -1, q[7] = {};
  row >> t;
  for (double& x : q) row >> x;
  const double q0[7] = {0, -0.4, 0, -2.0, 0, 1.6, 0.8};
  double diff = 0;
  for (int i = 0; i < 7; ++i) diff = std::max(diff, std::abs(q[i] - q0[i]));
  CHECK(t == 0.0);
  CHECK(diff > 0.05);
}

TEST_CASE("Ctrl+C while KOMO runs: abort KOMO, the kernel keeps running, a second one quits") {
  std::string tmpl = (fs::temp_directory_path() / "relact-experiment-XXXXXX").string();
  REQUIRE(mkdtemp(tmpl.data()) != nullptr);
  const fs::path out = tmpl;
  const std::string events = (out / "events.jsonl").string();
  Subprocess p(withIsolation({RELACT_BINARY, "run", std::string(EXPERIMENT_DIR) + "/interrupt.yaml",
                              "--out", out.string(), "--events", events, "--timeout", "300",
                              "--quiet"}));
  REQUIRE(waitForText(events, "(running KOMO)", 10.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  p.signal(SIGINT);
  // KOMO stops within one iteration, long before its solve (seconds) would end.
  CHECK(waitForText(events, "(abort KOMO)", 1.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  CHECK(p.running());  // the kernel goes on so that a strategy can react
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  p.signal(SIGINT);
  auto result = p.wait(10.0);
  INFO(result.err);
  CHECK(result.exitCode == 130);
  auto all = readEvents(events);
  std::vector<std::string> added;
  for (const auto& e : all)
    if (e.op == "add") added.push_back(e.tuple);
  CHECK(inOrder(added, {"(running KOMO)", "(abort KOMO)"}));
  CHECK(std::count(added.begin(), added.end(), "(conv KOMO)") == 0);
  CHECK_FALSE(fs::exists(out / "trajectory.dat"));
}
