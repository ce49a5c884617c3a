#pragma once
// The activity interface of the thesis (Appendix A.1), docs/activities.md.
#include <atomic>
#include <string>
#include <vector>

#include "relact/Params.h"
#include "relact/State.h"

namespace relact {

struct Activity {
  /// The fact that started this activity, printed without its parameters: "(Control pos endeff objA)".
  std::string fact;
  /// Seconds since the activity started (sum of the dt passed to activitySpinnerStep).
  double activityTime = 0.0;
  /// The fact's symbols: {"Control", "pos", "endeff", "objA"}.
  std::vector<std::string> symbols;
  /// The fact's parameter block.
  Params params;
  /// Current state; change it with ActivityS::changeState so the relational state follows.
  std::atomic<int> statenum{CONFIGURE};

  Activity() = default;
  Activity(const Activity&) = delete;
  Activity& operator=(const Activity&) = delete;
  /// noexcept(false) so that an error in a destructor reaches the kernel's exception barrier
  /// (as an error log line) instead of terminating the process.
  virtual ~Activity() noexcept(false) {}

  /// Called once after the fact, symbols and params are attached.
  virtual void configure() {}
  /// Called for every live activity on Ctrl+C (signum 2 == ABORT), on the kernel's thread.
  virtual void interruptHandler(int signum) { (void)signum; }
  /// Called every tick while the activity's fact holds.
  virtual void activitySpinnerStep(double dt) { (void)dt; }
};

}  // namespace relact
