#pragma once
// The patterns of a share section: `(pose _)` matches every fact (pose X) of arity 2, `_` any
// symbol, `?X` any symbol and the same one wherever ?X appears.
#include <vector>

#include "relational/Fact.h"

namespace relact::internal {

class FactFilter {
 public:
  explicit FactFilter(std::vector<Fact> patterns) : patterns_(std::move(patterns)) {}
  bool matches(const std::vector<std::string>& tuple) const;
  /// True when some pattern's first symbol is `predicate`, `_` or a variable.
  bool mayMatch(const std::string& predicate) const;
  bool empty() const { return patterns_.empty(); }

 private:
  std::vector<Fact> patterns_;
};

/// True when `tuple` has the pattern's arity and each symbol matches.
bool matchesPattern(const std::vector<std::string>& pattern, const std::vector<std::string>& tuple);

}  // namespace relact::internal
