#pragma once
// Which fact changes the shell's timeline leaves out: `hide (pose _)` keeps a sensor's pose
// updates from flooding the terminal. Hidden facts stay in the state and answer queries.
#include <mutex>
#include <string>
#include <vector>

#include "relational/Fact.h"

namespace relact::internal {

class TimelineFilter {
 public:
  /// Both safe from any thread: commands come from the terminal, events from the kernel.
  /// False when the pattern was hidden already / was not hidden.
  bool hide(const Fact& pattern);
  bool show(const Fact& pattern);
  bool hidden(const Fact& fact) const;
  std::vector<std::string> patterns() const;

 private:
  mutable std::mutex mutex_;
  std::vector<Fact> hidden_;
};

}  // namespace relact::internal
