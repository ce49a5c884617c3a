#include "share/FactFilter.h"

#include <algorithm>

namespace relact::internal {

FactFilter::FactFilter(const std::vector<Fact>& patterns) {
  for (const Fact& pattern : patterns) patterns_.emplace_back(pattern);
}

bool FactFilter::matches(const std::vector<std::string>& tuple) const {
  return std::any_of(patterns_.begin(), patterns_.end(),
                     [&](const FactPattern& p) { return p.matches(tuple); });
}

bool FactFilter::matches(const Fact& fact) const {
  return std::any_of(patterns_.begin(), patterns_.end(),
                     [&](const FactPattern& p) { return p.matches(fact); });
}

bool FactFilter::mayMatch(const std::string& predicate) const {
  return std::any_of(patterns_.begin(), patterns_.end(), [&](const FactPattern& p) {
    return p.arity() > 0 && (!p.predicate() || *p.predicate() == predicate);
  });
}

}  // namespace relact::internal
