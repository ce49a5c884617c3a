#include "core/RunMonitor.h"

#include "relational/Fact.h"

namespace relact::internal {

const char* toString(RunOutcome outcome) {
  switch (outcome) {
    case RunOutcome::Goal:
      return "goal reached";
    case RunOutcome::Fail:
      return "fail fact";
    case RunOutcome::Timeout:
      return "timeout";
    case RunOutcome::Quiescent:
      return "nothing left to do";
    case RunOutcome::Interrupted:
      return "interrupted";
    case RunOutcome::Stopped:
      return "stopped";
  }
  return "?";
}

void RunMonitor::expect(std::optional<Fact> goal, std::vector<Fact> fail) {
  goal_ = std::move(goal);
  fail_ = std::move(fail);
  goalPattern_ = goal_ ? FactPattern(*goal_) : FactPattern();
  failPatterns_.clear();
  for (const Fact& f : fail_) failPatterns_.emplace_back(f);
  goalSeen_ = false;
  failSeen_.assign(fail_.size(), false);
  firstFail_.clear();
}

void RunMonitor::addSightingListener(std::function<void(const Sighting&)> listener) {
  listeners_.push_back(std::move(listener));
}

void RunMonitor::observe(const ChangedFact& fact) {
  if (goal_ && !goalSeen_ && goalPattern_.matches(fact)) {
    goalSeen_ = true;
    report(true, *goal_, fact);
  }
  for (std::size_t i = 0; i < fail_.size(); ++i) {
    if (failSeen_[i] || !failPatterns_[i].matches(fact)) continue;
    failSeen_[i] = true;
    if (firstFail_.empty()) firstFail_ = fact.text();
    report(false, fail_[i], fact);
  }
}

void RunMonitor::report(bool goal, const Fact& pattern, const ChangedFact& fact) {
  if (listeners_.empty()) return;
  Sighting sighting{goal, pattern, fact.text()};
  for (const auto& listener : listeners_) listener(sighting);
}

bool RunMonitor::matches(const ChangedFact& fact, const Fact& pattern) {
  return FactPattern(pattern).matches(fact);
}

std::optional<RunResult> RunMonitor::verdict(const RunProgress& progress, double timeout) {
  const double t = progress.time;
  if (progress.quitRequested) return RunResult{RunOutcome::Interrupted, "interrupted twice", t};
  if (stopRequested_.exchange(false)) return RunResult{RunOutcome::Stopped, "stop requested", t};
  if (auto seen = sightingVerdict(t)) return seen;
  if (timeout > 0 && t >= timeout - 1e-9)
    return RunResult{RunOutcome::Timeout, "no goal after " + formatNumber(timeout) + " s", t};
  if (policy_.whenIdle && !goal_ && progress.idle)
    return RunResult{RunOutcome::Quiescent, "no activity, event or change left", t};
  return std::nullopt;
}

std::optional<RunResult> RunMonitor::sightingVerdict(double time) const {
  if (policy_.onGoal && goalSeen_) return RunResult{RunOutcome::Goal, toString(*goal_), time};
  if (policy_.onFail && !firstFail_.empty()) return RunResult{RunOutcome::Fail, firstFail_, time};
  return std::nullopt;
}

}  // namespace relact::internal
