#pragma once
// The shell matches the scenario's goal and fail facts and its timeline filters with the one
// fact pattern of the kernel (docs/facts-and-rules.md, "Patterns").
#include "relational/FactPattern.h"

namespace relact::internal {

/// Whether `fact` matches `pattern` (a repeated `?X` must stand for the same symbol).
inline bool matchesPattern(const Fact& pattern, const Fact& fact) {
  return FactPattern(pattern).matches(fact);
}

}  // namespace relact::internal
