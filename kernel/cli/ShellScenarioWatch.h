#pragma once
// A scenario's goal and fail facts in a shell: they do not end the run (the user decides when
// to leave); the shell says when each first holds.
#include <optional>
#include <string>
#include <vector>

#include "core/Kernel.h"

namespace relact::internal {

class ScenarioWatch {
 public:
  /// Takes the goal and fail facts out of `scenario`.
  explicit ScenarioWatch(Scenario& scenario);
  /// For an added fact that matches the goal or a fail fact for the first time, the notice to
  /// print after it. Called on the kernel thread, with the listener's event and its fact.
  std::optional<std::string> noticeFor(const FactEvent& event, const Fact& fact);

 private:
  std::optional<Fact> goal_;
  std::vector<Fact> fail_;
  bool goalSeen_ = false;
  std::vector<bool> failSeen_;
};

}  // namespace relact::internal
