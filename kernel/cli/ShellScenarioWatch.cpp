#include "cli/ShellScenarioWatch.h"

#include "cli/ShellFactPattern.h"

namespace relact::internal {

ScenarioWatch::ScenarioWatch(Scenario& scenario)
    : goal_(std::move(scenario.goal)), fail_(std::move(scenario.fail)), failSeen_(fail_.size()) {
  scenario.goal.reset();
  scenario.fail.clear();
}

std::optional<std::string> ScenarioWatch::noticeFor(const FactEvent& event, const Fact& fact) {
  if (event.op != ChangeOp::Add) return std::nullopt;
  if (goal_ && !goalSeen_ && matchesPattern(*goal_, fact)) {
    goalSeen_ = true;
    return "shell: the scenario's goal " + toString(*goal_) + " holds (the shell keeps running)";
  }
  for (std::size_t i = 0; i < fail_.size(); ++i) {
    if (failSeen_[i] || !matchesPattern(fail_[i], fact)) continue;
    failSeen_[i] = true;
    return "shell: the scenario's fail fact " + toString(fail_[i]) +
           " holds (the shell keeps running)";
  }
  return std::nullopt;
}

}  // namespace relact::internal
