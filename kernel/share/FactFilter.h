#pragma once
// The patterns of a share section: `(pose _)` matches every fact (pose X) of arity 2, `_` any
// symbol, `?X` any symbol and the same one wherever ?X appears — the kernel's one fact pattern
// (docs/facts-and-rules.md, "Patterns").
#include <string>
#include <vector>

#include "relational/Fact.h"
#include "relational/FactPattern.h"

namespace relact::internal {

class FactFilter {
 public:
  explicit FactFilter(const std::vector<Fact>& patterns);
  /// True when some pattern matches the tuple (a fact without parameters or value).
  bool matches(const std::vector<std::string>& tuple) const;
  /// True when some pattern matches the fact, its parameters and value included.
  bool matches(const Fact& fact) const;
  /// True when some pattern's first symbol is `predicate`, `_` or a variable.
  bool mayMatch(const std::string& predicate) const;
  bool empty() const { return patterns_.empty(); }

 private:
  std::vector<FactPattern> patterns_;
};

}  // namespace relact::internal
