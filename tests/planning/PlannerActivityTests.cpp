// The built-in Planner activity in the kernel: without a robot, with bad parameters, and the loop
// on the simulated arm (configs/planning/robot.yaml), twice, with identical event logs.
#include <cstdio>
#include <fstream>
#include <sstream>

#include "PlanningTestSupport.h"

namespace {

using relact::internal::testing::CommandOutput;
using relact::internal::testing::runRelact;

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string tmp(const std::string& name) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir ? dir : "/tmp") + "/relact_planning_" + name;
}

const std::string kData = std::string(RELACT_SOURCE_DIR) + "/tests/planning/data/";

}  // namespace

TEST_SUITE("planning.planner") {
  TEST_CASE("without a robot the go-facts' times pass with the kernel's and QUIT converges") {
    std::string events = tmp("sim.jsonl");
    CommandOutput out = runRelact("run " + kData + "planner_sim.yaml --quiet --events " + events);
    CHECK_MESSAGE(out.status == 0, out.text);
    std::string log = slurp(events);
    CHECK(log.find("\"(decision slowFit p1)\"") != std::string::npos);
    // slowFit takes 3.5 s of kernel time.
    CHECK(log.find("{\"t\": 3.5") != std::string::npos);
    CHECK(log.find("(conv Planner)") != std::string::npos);
  }

  TEST_CASE("bad parameters are errors naming the activity, the key, the type and the value") {
    std::string state = tmp("bad.state");
    CommandOutput out = runRelact("run " + kData + "planner_bad_param.yaml --quiet --final-state " + state);
    CHECK(out.status == 1);
    std::string facts = slurp(state);
    CHECK(facts.find("(error Planner){ msg=\"Planner: unknown parameter 'budget' (given 5;") !=
          std::string::npos);
    CHECK(facts.find("(error Planner second){ msg=\"Planner: parameter 'rollouts' must be a "
                     "number, not the string \\\"many\\\"\" }") != std::string::npos);
    CHECK(facts.find("(fileerr Planner third)") != std::string::npos);
    CHECK(facts.find("missing.g") != std::string::npos);
  }

  TEST_CASE("on the arm: a blocked reach fails with moveerr, the counts change, objB instead") {
    std::string scenario = std::string(RELACT_SOURCE_DIR) + "/configs/planning/robot.yaml";
    std::string first = tmp("robot1.jsonl"), second = tmp("robot2.jsonl");
    CommandOutput a = runRelact("run " + scenario + " --quiet --events " + first);
    REQUIRE_MESSAGE(a.status == 0, a.text);
    CommandOutput b = runRelact("run " + scenario + " --quiet --events " + second);
    CHECK(b.status == 0);
    std::string log = slurp(first);
    CHECK(log == slurp(second));  // lockstep runs repeat exactly
    auto at = [&](const std::string& text) {
      std::size_t p = log.find(text);
      CHECK_MESSAGE(p != std::string::npos, text);
      return p;
    };
    std::size_t reachA = at("\"add\", \"fact\": \"(decision reachA)\"");
    std::size_t moveerr = at("\"add\", \"fact\": \"(moveerr Control pos endeff objA)");
    std::size_t counts = at("(outcomes reachedA){ counts=[1.8, 1.2] p=[0.6, 0.4] }");
    std::size_t reachB = at("\"add\", \"fact\": \"(decision reachB)\"");
    std::size_t home = at("\"add\", \"fact\": \"(conv Control pos endeff home)\"");
    std::size_t done = at("\"add\", \"fact\": \"(conv Planner)\"");
    CHECK(reachA < moveerr);
    CHECK(moveerr < counts);
    CHECK(counts < reachB);
    CHECK(reachB < home);
    CHECK(home < done);
  }
}
