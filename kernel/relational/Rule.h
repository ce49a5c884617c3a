#pragma once
// A first-order rule (docs/facts-and-rules.md): when every positive condition holds and no negated
// condition does, for some binding of its variables, the effects are applied once for that binding.
#include <optional>
#include <string>
#include <vector>

#include "relational/Fact.h"

namespace relact::internal {

struct Rule {
  std::string name;
  /// Symbols of the conditions and effects that are variables (declared, since activity names
  /// are capitalised and case cannot mark variables).
  std::vector<std::string> vars;
  /// negated: negation as failure ("no such fact"). A variable that appears only in negated
  /// conditions is existential there: `(busy Y)!` means "no busy fact at all".
  std::vector<Fact> conditions;
  /// negated: remove the fact; otherwise add it with its parameters and value.
  std::vector<Fact> effects;
  /// How often the rule may fire in a run (until ForwardChainer::reset); none: unbounded.
  std::optional<int> maxFires;
  /// Where the rule was declared ("file:line"), for messages.
  std::string origin;

  bool isVariable(const std::string& symbol) const;
};

/// Why the rule is malformed, or "" if it is fine: a variable of an effect that no positive
/// condition binds, parameters or a value on a condition, a bad variable name, max_fires < 0.
std::string checkRule(const Rule& rule);

/// One line: `name: [vars] (c1) (c2)! -> (e1) (e2)!`.
std::string toString(const Rule& rule);

}  // namespace relact::internal
