#include "cli/ShellTimelineFilter.h"

#include <algorithm>

#include "cli/ShellFactPattern.h"

namespace relact::internal {
namespace {

bool sameTuple(const Fact& a, const Fact& b) {
  return a.symbols == b.symbols;
}

}  // namespace

bool TimelineFilter::hide(const Fact& pattern) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const Fact& p : hidden_)
    if (sameTuple(p, pattern)) return false;
  hidden_.push_back(pattern);
  return true;
}

bool TimelineFilter::show(const Fact& pattern) {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = std::find_if(hidden_.begin(), hidden_.end(),
                               [&](const Fact& p) { return sameTuple(p, pattern); });
  if (it == hidden_.end()) return false;
  hidden_.erase(it);
  return true;
}

bool TimelineFilter::hidden(const Fact& fact) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::any_of(hidden_.begin(), hidden_.end(),
                     [&](const Fact& p) { return matchesPattern(p, fact); });
}

std::vector<std::string> TimelineFilter::patterns() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> out;
  for (const Fact& p : hidden_) out.push_back(p.tupleString());
  return out;
}

}  // namespace relact::internal
