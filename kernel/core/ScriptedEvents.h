#pragma once
// The scenario's timed events (docs/scenario.md, `events:`): a fact added or removed, or an
// object moved, at a kernel time or a delay after a fact first holds. Fired at tick boundaries.
#include <string>
#include <vector>

#include "core/Logger.h"
#include "core/Scenario.h"
#include "core/SharedState.h"

namespace relact::internal {

class SimWorld;

class ScriptedEvents {
 public:
  ScriptedEvents(SharedState& state, Logger& logger) : state_(state), logger_(logger) {}

  /// Replaces the schedule. `file` names the scenario in messages; `world` moves objects (null
  /// when the scenario has none: a move is then reported and skipped).
  void schedule(std::vector<ScriptedEvent> events, std::string file, SimWorld* world);
  /// Fires every event due at kernel time `time`, in the scenario's order, each once. An event
  /// with `when` is armed at the first call that finds its fact true.
  void fireDue(double time);
  /// True while some event has not fired yet.
  bool pending() const;

 private:
  bool due(std::size_t index, double time);
  void fire(const ScriptedEvent& event);
  void move(const ScriptedEvent& event);
  std::string where(const ScriptedEvent& event) const;

  SharedState& state_;
  Logger& logger_;
  std::vector<ScriptedEvent> events_;
  std::vector<bool> fired_;
  std::vector<double> armedAt_;  ///< kernel time its `when` fact first held, -1 before
  std::string file_;
  SimWorld* world_ = nullptr;
};

}  // namespace relact::internal
