#pragma once
// Matching a fact against a pattern as the kernel matches goal and fail facts.
#include <string>

#include "relational/Fact.h"

namespace relact::internal {

/// Same arity, and each symbol equal, '_' or a variable '?X'.
inline bool matchesPattern(const Fact& pattern, const Fact& fact) {
  if (pattern.symbols.size() != fact.symbols.size()) return false;
  for (std::size_t i = 0; i < fact.symbols.size(); ++i) {
    const std::string& p = pattern.symbols[i];
    if (p != "_" && p[0] != '?' && p != fact.symbols[i]) return false;
  }
  return true;
}

}  // namespace relact::internal
