#pragma once
// A kernel driven by a script (thesis §5.2, docs/scripting.md): the kernel ticks on a thread of its
// own; in lockstep only while the script waits, so that simulated time passes exactly while the
// script waits and what a script does is deterministic in simulated time; in realtime always.
// Pure C++: the Python binding (module.cpp) adds the GIL and signal handling around it.
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/Kernel.h"

namespace relact::internal {

/// Using a session that is closed, or whose kernel has stopped.
class SessionError : public std::runtime_error {
 public:
  explicit SessionError(const std::string& message);
};

struct SessionOptions {
  std::string scenarioFile;
  std::optional<ClockMode> clock;  ///< overrides the scenario's kernel.clock
  bool rules = true;               ///< load the scenario's rules (and rule-file facts)
  bool facts = true;               ///< add the scenario's initial facts
  std::string outputDir = ".";
  std::vector<std::string> pluginFolders;
  bool quiet = false;  ///< no kernel log lines on stderr
};

struct SessionEvent {
  double time;
  bool added;
  std::string fact;
};

enum class WaitStatus { Pending, Done, Timeout, Closed, Failed };

/// What a wait waits for. Checked on the kernel thread after every tick.
struct WaitCondition {
  enum class Kind { ActivityChange, FactHolds, Time } kind = Kind::Time;
  std::string activity;               ///< ActivityChange: the activity's key, "(KOMO)"
  std::vector<std::string> patterns;  ///< FactHolds: any of these
  double deadline = -1;               ///< kernel seconds; < 0: none
};

class ScriptSession {
 public:
  /// Loads the scenario and starts the kernel thread. Throws InputError on a bad scenario.
  explicit ScriptSession(SessionOptions options);
  ~ScriptSession();
  ScriptSession(const ScriptSession&) = delete;
  ScriptSession& operator=(const ScriptSession&) = delete;

  /// Adds a fact, or removes it with a trailing '!'; takes effect at the next tick.
  void fact(const std::string& text);
  bool isTrue(const std::string& text) const;
  std::vector<std::string> query(const std::string& pattern) const;
  std::vector<std::string> facts() const;
  /// The share name of the kernel a shared fact came from (docs/sharing.md), "" for this one's.
  std::string origin(const std::string& fact) const;
  std::vector<std::string> scenarioFacts() const;
  std::vector<SessionEvent> events() const;
  double time() const;
  double scenarioTimeout() const { return scenarioTimeout_; }
  bool lockstep() const { return lockstep_; }
  /// The state fact of an activity now, e.g. "(conv KOMO)", or nothing when it does not run.
  std::optional<std::string> activityState(const std::string& activity) const;
  /// The key of the activity that `text` names: "KOMO" and "(KOMO)" give "(KOMO)".
  static std::string activityKey(const std::string& text);

  /// Registers a wait; the kernel (in lockstep) ticks until it is over. Returns its id.
  std::uint64_t beginWait(WaitCondition condition);
  /// Blocks for at most wallSeconds; Pending when the wait is not over yet.
  WaitStatus block(std::uint64_t id, double wallSeconds);
  /// Forgets a wait (finished or not).
  void endWait(std::uint64_t id);
  /// The script has seen `fact` (waitFor returned it): when it is an activity's state fact, a
  /// later waitForActivity of that activity waits for the next change.
  void noteSeen(const std::string& fact);

  /// Ctrl+C as docs/activities.md has it: the kernel calls interruptHandler(2) of every live
  /// activity.
  void interrupt();
  /// Stops the kernel thread and destroys every activity (destructors run). Idempotent.
  void close();
  bool closed() const;
  /// Why the session ended on its own ("" while it runs): the kernel's error or its quitting.
  std::string failure() const;

 private:
  struct Wait {
    WaitCondition condition;
    std::uint64_t seenChanges = 0;
    WaitStatus status = WaitStatus::Pending;
  };

  void kernelLoop();
  bool mustTick() const;
  void onFact(const FactEvent& event);
  WaitStatus evaluate(const Wait& wait) const;
  void finishWaits();
  void finishAll(WaitStatus status);
  std::uint64_t changesOf(const std::string& key) const;
  void requireOpen() const;  ///< with mutex_ held
  void requireOpenLocked() const;

  SessionOptions options_;
  Scenario scenario_;
  bool lockstep_ = true;
  double scenarioTimeout_ = 0;

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::uint64_t, Wait> waits_;
  std::uint64_t nextWait_ = 1;
  std::map<std::string, std::uint64_t> stateChanges_;  ///< per activity key
  std::map<std::string, std::uint64_t> seenChanges_;   ///< what the script has looked at
  /// Per activity key, its current state fact: {tuple, full text}.
  std::map<std::string, std::pair<std::string, std::string>> stateFacts_;
  std::vector<std::string> scenarioFacts_;
  std::vector<SessionEvent> events_;
  bool closing_ = false;
  bool closed_ = false;
  std::string failure_;
  // After the members its listener uses, so that they outlive it; before the thread that ticks it.
  Kernel kernel_;
  std::thread thread_;
};

}  // namespace relact::internal
