// The run's monitor: which added facts meet the goal and fail patterns, and which end conditions
// end a run under each stop policy.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "core/Kernel.h"
#include "core/RunMonitor.h"
#include "relational/FactParser.h"

using namespace relact::internal;

namespace {

Fact fact(const std::string& text) {
  return parseFact(text, "test");
}

/// `monitor` expecting the goal `goal` ("" for none) and the fail facts `fail`.
void expect(RunMonitor& monitor, const std::string& goal, const std::vector<std::string>& fail) {
  std::vector<Fact> failFacts;
  for (const std::string& f : fail) failFacts.push_back(fact(f));
  monitor.expect(goal.empty() ? std::nullopt : std::optional<Fact>(fact(goal)), failFacts);
}

/// The outcome's name, "none" while the run goes on.
std::string outcome(const std::optional<RunResult>& result) {
  return result ? toString(result->outcome) : "none";
}

RunProgress at(double time, bool idle = false) {
  return RunProgress{time, false, idle};
}

}  // namespace

TEST_CASE("goal and fail patterns: '_' matches any symbol, ?X binds; arity and constants agree") {
  const Fact pattern = fact("(on ?X _)");
  CHECK(RunMonitor::matches(fact("(on a b)"), pattern));
  CHECK(RunMonitor::matches(fact("(on a b){ weight=2 }"), pattern));  // parameters do not count
  CHECK_FALSE(RunMonitor::matches(fact("(on a)"), pattern));
  CHECK_FALSE(RunMonitor::matches(fact("(on a b c)"), pattern));
  CHECK_FALSE(RunMonitor::matches(fact("(under a b)"), pattern));
  CHECK(RunMonitor::matches(fact("(under a b)"), fact("(_ a b)")));
  CHECK_FALSE(RunMonitor::matches(fact("(on a c)"), fact("(on a b)")));
  // A repeated variable stands for one symbol, as isTrue and queries have it.
  CHECK_FALSE(RunMonitor::matches(fact("(on a b)"), fact("(on ?X ?X)")));
  CHECK(RunMonitor::matches(fact("(on a a)"), fact("(on ?X ?X)")));
}

TEST_CASE("the goal ends the run with the pattern as the reason; a fail fact with the fact") {
  RunMonitor goal;
  expect(goal, "(conv Timer ?X)", {"(error _ _)"});
  CHECK_FALSE(goal.verdict(at(0.5), 0.0));
  goal.observe(fact("(conv Timer t)"));
  auto result = goal.verdict(at(0.5), 0.0);
  REQUIRE(result);
  CHECK(outcome(result) == toString(RunOutcome::Goal));
  CHECK(result->reason == "(conv Timer ?X)");
  CHECK(result->time == 0.5);

  RunMonitor fail;
  expect(fail, "(conv Timer ?X)", {"(error _ _)", "(broken _)"});
  fail.observe(fact("(broken arm)"));
  fail.observe(fact("(error Timer t)"));
  result = fail.verdict(at(1.0), 0.0);
  REQUIRE(result);
  CHECK(outcome(result) == toString(RunOutcome::Fail));
  CHECK(result->reason == "(broken arm)");  // the first fail fact seen
}

TEST_CASE("a goal seen with a fail fact wins; a stop request and a second interrupt come first") {
  RunMonitor monitor;
  expect(monitor, "(done)", {"(broken)"});
  monitor.observe(fact("(broken)"));
  monitor.observe(fact("(done)"));
  CHECK(outcome(monitor.verdict(at(1.0), 0.0)) == toString(RunOutcome::Goal));
  monitor.requestStop();
  CHECK(outcome(monitor.verdict(at(1.0), 0.0)) == toString(RunOutcome::Stopped));
  CHECK(outcome(monitor.verdict(at(1.0), 0.0)) ==
        toString(RunOutcome::Goal));  // a request stops once
  monitor.requestStop();
  CHECK(outcome(monitor.verdict(RunProgress{1.0, true, false}, 0.0)) ==
        toString(RunOutcome::Interrupted));
}

TEST_CASE("timeout, and an idle run ends only when there is no goal to wait for") {
  RunMonitor waiting;
  expect(waiting, "(done)", {});
  CHECK_FALSE(waiting.verdict(at(1.0, true), 0.0));  // no timeout: it waits for the goal
  auto result = waiting.verdict(at(2.0, true), 2.0);
  REQUIRE(result);
  CHECK(outcome(result) == toString(RunOutcome::Timeout));
  CHECK(result->reason == "no goal after 2 s");

  RunMonitor noGoal;
  expect(noGoal, "", {"(broken)"});
  CHECK_FALSE(noGoal.verdict(at(1.0, false), 0.0));
  result = noGoal.verdict(at(1.0, true), 0.0);
  REQUIRE(result);
  CHECK(outcome(result) == toString(RunOutcome::Quiescent));
}

TEST_CASE("StopPolicy::userDecides: goal, fail and idleness are reported, the run goes on") {
  RunMonitor monitor;
  expect(monitor, "(at ?X)", {"(broken _)", "(lost)"});
  monitor.setPolicy(StopPolicy::userDecides());
  std::vector<std::string> seen;
  monitor.addSightingListener([&](const Sighting& s) {
    seen.push_back(std::string(s.goal ? "goal " : "fail ") + toString(s.pattern) + " by " + s.fact);
  });
  monitor.observe(fact("(at home)"));
  monitor.observe(fact("(at work)"));  // the goal is reported once
  monitor.observe(fact("(broken arm)"));
  monitor.observe(fact("(lost)"));
  monitor.observe(fact("(broken leg)"));
  CHECK(seen == std::vector<std::string>{"goal (at ?X) by (at home)",
                                         "fail (broken _) by (broken arm)",
                                         "fail (lost) by (lost)"});
  CHECK_FALSE(monitor.verdict(at(5.0, true), 0.0));
  CHECK(outcome(monitor.verdict(at(5.0, true), 5.0)) == toString(RunOutcome::Timeout));
  monitor.requestStop();
  CHECK(outcome(monitor.verdict(at(5.0), 0.0)) == toString(RunOutcome::Stopped));
}

TEST_CASE("expect() starts a new run: what was seen before is forgotten") {
  RunMonitor monitor;
  expect(monitor, "(done)", {});
  monitor.observe(fact("(done)"));
  REQUIRE(monitor.verdict(at(1.0), 0.0));
  monitor.expect(fact("(done)"), {});
  CHECK_FALSE(monitor.verdict(at(1.0), 0.0));
}

TEST_CASE("through a kernel: the goal ends run(); with userDecides the same run goes to timeout") {
  Scenario scenario;
  scenario.goal = fact("(done)");
  scenario.facts = {fact("(done)")};
  KernelOptions options;
  options.loadBundledPlugins = false;
  options.logStream = nullptr;
  {
    Kernel kernel(options);
    kernel.load(scenario);
    RunResult result = kernel.run(0.05);
    CHECK(toString(result.outcome) == std::string(toString(RunOutcome::Goal)));
    CHECK(kernel.ticks() == 0);
  }
  Kernel kernel(options);
  std::vector<std::string> seen;
  kernel.monitor().addSightingListener([&](const Sighting& s) { seen.push_back(s.fact); });
  kernel.monitor().setPolicy(StopPolicy::userDecides());
  kernel.load(scenario);
  RunResult result = kernel.run(0.05);
  CHECK(toString(result.outcome) == std::string(toString(RunOutcome::Timeout)));
  CHECK(result.time == doctest::Approx(0.05));
  CHECK(seen == std::vector<std::string>{"(done)"});
  CHECK(kernel.scenario().goal.has_value());  // the scenario is left as it was given
}
