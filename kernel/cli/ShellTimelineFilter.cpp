#include "cli/ShellTimelineFilter.h"

#include <algorithm>

#include "cli/ShellFactPattern.h"
#include "relational/FactParser.h"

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
  auto matches = [&](const Fact& p) { return matchesPattern(p, fact); };
  return std::any_of(hidden_.begin(), hidden_.end(), matches) &&
         std::none_of(shownAlways_.begin(), shownAlways_.end(), matches);
}

void TimelineFilter::showAlways(const Fact& pattern) {
  std::lock_guard<std::mutex> lock(mutex_);
  shownAlways_.push_back(pattern);
}

bool TimelineFilter::empty() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return hidden_.empty();
}

void addTimelinePatterns(TimelineFilter& filter, const std::vector<std::string>& hide,
                         const std::vector<std::string>& show) {
  auto pattern = [](const std::string& text, const char* flag) {
    const bool bare = text.empty() || text.front() != '(';
    return parseFact(bare ? "(" + text + ")" : text, flag);
  };
  for (const std::string& p : hide) filter.hide(pattern(p, "--hide"));
  for (const std::string& p : show) filter.showAlways(pattern(p, "--show"));
}

std::vector<std::string> TimelineFilter::patterns() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> out;
  for (const Fact& p : hidden_) out.push_back(p.tupleString());
  return out;
}

}  // namespace relact::internal
