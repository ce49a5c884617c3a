// `relact plan`: the --json line, --trace, and exit 2 on bad input.
#include <cstdio>
#include <fstream>
#include <regex>

#include "PlanningTestSupport.h"

namespace {

using relact::internal::testing::CommandOutput;

CommandOutput run(const std::string& arguments) {
  return relact::internal::testing::runRelact("plan " + arguments);
}

std::string lastLine(const std::string& text) {
  std::size_t end = text.find_last_not_of('\n');
  std::size_t begin = text.rfind('\n', end);
  return text.substr(begin == std::string::npos ? 0 : begin + 1, end - begin);
}

const std::string kDomains = std::string(RELACT_SOURCE_DIR) + "/configs/planning/";

}  // namespace

TEST_SUITE("planning.command") {
  TEST_CASE("--json ends the output with the summary line") {
    CommandOutput out = run(kDomains + "trap.g --solver mcts --episodes 3 --seed 2 --rollouts 200 --json");
    CHECK(out.status == 0);
    std::regex line(
        R"(\{"episodes":3,"success_rate":1,"mean_duration":3\.5,"mean_return":6\.3,)"
        R"("mean_decisions":2,"ms_per_decision":[0-9.e+-]+\})");
    CHECK_MESSAGE(std::regex_match(lastLine(out.text), line), out.text);
  }

  TEST_CASE("--trace prints each decision, outcome and time") {
    CommandOutput out = run(kDomains + "two_actions.g --solver exact --trace");
    CHECK(out.status == 0);
    CHECK(out.text.find("episode 1 decision 1 t=0: quickGrasp handL objA") != std::string::npos);
    CHECK(out.text.find("WAIT (1.5 s) ended (quick handL objA) outcome") != std::string::npos);
  }

  TEST_CASE("bad input exits 2 with file, line and column") {
    std::string path = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") +
                       "/relact_plan_bad.g";
    std::ofstream(path) << "a\nSTART_STATE { (a b) }\n";
    CommandOutput bad = run(path);
    CHECK(bad.status == 2);
    CHECK(bad.text.find(path + ":2:15: ") != std::string::npos);
    CHECK(run(kDomains + "trap.g --solver greedy").status == 2);
    CHECK(run(kDomains + "trap.g --episodes 0").status == 2);
    CHECK(run("/nonexistent.g").status == 2);
    CHECK(run(kDomains + "cam_any.g --solver exact --rollouts 5 --budget-ms 5").status == 2);
  }
}
