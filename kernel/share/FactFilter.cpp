#include "share/FactFilter.h"

#include <map>

namespace relact::internal {

bool matchesPattern(const std::vector<std::string>& pattern, const std::vector<std::string>& tuple) {
  if (pattern.size() != tuple.size()) return false;
  std::map<std::string, const std::string*> bound;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    const std::string& p = pattern[i];
    if (p == "_") continue;
    if (p[0] == '?') {
      auto [it, fresh] = bound.emplace(p, &tuple[i]);
      if (!fresh && *it->second != tuple[i]) return false;
      continue;
    }
    if (p != tuple[i]) return false;
  }
  return true;
}

bool FactFilter::matches(const std::vector<std::string>& tuple) const {
  for (const Fact& pattern : patterns_)
    if (matchesPattern(pattern.symbols, tuple)) return true;
  return false;
}

bool FactFilter::mayMatch(const std::string& predicate) const {
  for (const Fact& pattern : patterns_) {
    if (pattern.symbols.empty()) continue;
    const std::string& head = pattern.symbols.front();
    if (head == predicate || head == "_" || head[0] == '?') return true;
  }
  return false;
}

}  // namespace relact::internal
