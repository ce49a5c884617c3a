#include "relational/RuleSet.h"

#include <stdexcept>

namespace relact::internal {

void RuleSet::add(Rule rule) {
  if (std::string problem = checkRule(rule); !problem.empty())
    throw std::invalid_argument("RuleSet::add: " + problem);
  if (const Rule* taken = find(rule.name))
    throw std::invalid_argument("RuleSet::add: rule name '" + rule.name + "' is already used" +
                                (taken->origin.empty() ? "" : " at " + taken->origin));
  rules_.push_back(std::move(rule));
}

void RuleSet::append(RuleSet other) {
  for (Rule& rule : other.rules_) add(std::move(rule));
  for (Fact& fact : other.facts_) facts_.push_back(std::move(fact));
}

const Rule* RuleSet::find(const std::string& name) const {
  for (const Rule& rule : rules_)
    if (rule.name == name) return &rule;
  return nullptr;
}

}  // namespace relact::internal
