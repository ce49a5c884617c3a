#pragma once
// Why and when Kernel::run() ends: the scenario's goal and fail facts, a stop request, the
// timeout, and a run with nothing left to do. What ends a run is the StopPolicy's choice, so a
// shell or a script keeps the kernel alive without editing the scenario.
#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "relational/ChangedFact.h"
#include "relational/Fact.h"
#include "relational/FactPattern.h"

namespace relact::internal {

enum class RunOutcome { Goal, Fail, Timeout, Quiescent, Interrupted, Stopped };

struct RunResult {
  RunOutcome outcome = RunOutcome::Timeout;
  std::string reason;
  double time = 0.0;
};

const char* toString(RunOutcome outcome);

/// Which of the run's end conditions end it. A stop request, a second interrupt and the timeout
/// always do.
struct StopPolicy {
  bool onGoal = true;  ///< the scenario's goal fact holds
  bool onFail = true;  ///< one of its fail facts holds
  /// No goal to wait for, no activity, no pending event and nothing changed in the last tick.
  bool whenIdle = true;
  /// A person or a script decides when to leave: goal, fail and idleness are only reported.
  static StopPolicy userDecides() { return {false, false, false}; }
};

/// A goal or fail pattern that holds for the first time in this run.
struct Sighting {
  bool goal;            ///< the goal; otherwise a fail fact
  const Fact& pattern;  ///< as the scenario gives it
  std::string fact;     ///< the added fact that matched
};

/// What the kernel knows at a tick boundary, for the monitor to judge.
struct RunProgress {
  double time = 0.0;
  bool quitRequested = false;  ///< a second interrupt within 2 s
  bool idle = false;           ///< no activity, no pending event, no change in the last tick
};

class RunMonitor {
 public:
  /// The run's goal (none: the run waits for nothing) and fail facts.
  void expect(std::optional<Fact> goal, std::vector<Fact> fail);
  void setPolicy(const StopPolicy& policy) { policy_ = policy; }
  /// Called on the kernel thread with each sighting, after the fact's listeners.
  void addSightingListener(std::function<void(const Sighting&)> listener);

  /// Looks at a fact just added to the state (on the kernel thread).
  void observe(const ChangedFact& fact);
  /// Whether `fact` matches `pattern` as goal and fail facts are matched: by the one fact
  /// pattern rule (relational/FactPattern.h), as isTrue, queries and the shell match.
  static bool matches(const ChangedFact& fact, const Fact& pattern);

  /// Makes the run end at the next tick boundary (RunOutcome::Stopped). Safe from any thread.
  void requestStop() { stopRequested_.store(true); }
  /// The result the run ends with now, or nothing when it goes on. `timeout` <= 0: none.
  std::optional<RunResult> verdict(const RunProgress& progress, double timeout);

 private:
  std::optional<RunResult> sightingVerdict(double time) const;
  void report(bool goal, const Fact& pattern, const ChangedFact& fact);

  std::optional<Fact> goal_;
  std::vector<Fact> fail_;
  FactPattern goalPattern_;               ///< goal_, compiled once
  std::vector<FactPattern> failPatterns_;  ///< fail_, compiled once
  StopPolicy policy_;
  std::vector<std::function<void(const Sighting&)>> listeners_;
  bool goalSeen_ = false;
  std::vector<bool> failSeen_;  ///< per fail pattern
  std::string firstFail_;       ///< the first fact that matched a fail pattern
  std::atomic<bool> stopRequested_{false};
};

}  // namespace relact::internal
