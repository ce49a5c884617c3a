#pragma once
// An ordered set of rules (declaration order is firing order within a chaining step), plus the
// facts that an original-format file declared next to its rules.
#include <string>
#include <vector>

#include "relational/Fact.h"
#include "relational/Rule.h"

namespace relact::internal {

class RuleSet {
 public:
  /// std::invalid_argument if checkRule() finds the rule malformed or its name is taken.
  void add(Rule rule);
  /// Appends the rules and facts of `other` (a scenario merges its rules_files and rules).
  void append(RuleSet other);
  void addFact(Fact fact) { facts_.push_back(std::move(fact)); }

  const std::vector<Rule>& rules() const { return rules_; }
  /// Facts listed in an original-format rule file; the kernel adds them to the initial state.
  const std::vector<Fact>& facts() const { return facts_; }
  const Rule* find(const std::string& name) const;
  std::size_t size() const { return rules_.size(); }
  bool empty() const { return rules_.empty(); }
  auto begin() const { return rules_.begin(); }
  auto end() const { return rules_.end(); }

 private:
  std::vector<Rule> rules_;
  std::vector<Fact> facts_;
};

}  // namespace relact::internal
