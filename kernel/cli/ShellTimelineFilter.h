#pragma once
// Which fact changes the timeline of the shell and of `relact run` leaves out: `hide (pose _)`
// (`--hide '(pose _)'`) keeps a sensor's pose updates from flooding the terminal. Hidden facts
// stay in the state, answer queries and go to --events.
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
  /// Facts matching `pattern` print even where a hidden pattern matches them (`relact run
  /// --hide '(pose _)' --show '(pose objA)'`).
  void showAlways(const Fact& pattern);
  /// Nothing hidden: every change prints.
  bool empty() const;

 private:
  mutable std::mutex mutex_;
  std::vector<Fact> hidden_;
  std::vector<Fact> shownAlways_;
};

/// Adds the patterns of `relact run --hide PATTERN... --show PATTERN...`: a fact with `_` or ?X
/// for any symbol, the parentheses optional. Throws InputError on a malformed pattern.
void addTimelinePatterns(TimelineFilter& filter, const std::vector<std::string>& hide,
                         const std::vector<std::string>& show);

}  // namespace relact::internal
