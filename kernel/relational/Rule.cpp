#include "relational/Rule.h"

#include <algorithm>

namespace relact::internal {

bool Rule::isVariable(const std::string& symbol) const {
  return std::find(vars.begin(), vars.end(), symbol) != vars.end();
}

std::string checkRule(const Rule& rule) {
  std::string what = "rule '" + rule.name + "': ";
  for (std::size_t i = 0; i < rule.vars.size(); ++i) {
    if (!isSymbol(rule.vars[i]))
      return what + "'" + rule.vars[i] + "' is not a valid variable name";
    if (std::find(rule.vars.begin(), rule.vars.begin() + i, rule.vars[i]) != rule.vars.begin() + i)
      return what + "variable '" + rule.vars[i] + "' is declared twice";
  }
  for (const Fact& condition : rule.conditions) {
    if (!condition.params.empty())
      return what + "condition " + toString(condition) +
             " has parameters; conditions match tuples only";
    if (condition.value)
      return what + "condition " + toString(condition) +
             " has a value; conditions match tuples only";
  }
  auto boundByCondition = [&](const std::string& var) {
    return std::any_of(rule.conditions.begin(), rule.conditions.end(), [&](const Fact& c) {
      return !c.negated && std::find(c.symbols.begin(), c.symbols.end(), var) != c.symbols.end();
    });
  };
  for (const Fact& effect : rule.effects) {
    if (effect.negated && (!effect.params.empty() || effect.value))
      return what + "removal effect " + toString(effect) + " cannot carry parameters or a value";
    for (const std::string& symbol : effect.symbols)
      if (rule.isVariable(symbol) && !boundByCondition(symbol))
        return what + "variable '" + symbol + "' in effect " + toString(effect) +
               " is not bound by any positive condition";
  }
  if (rule.maxFires && *rule.maxFires < 0)
    return what + "max_fires must be 0 or more, not " + std::to_string(*rule.maxFires);
  return "";
}

std::string toString(const Rule& rule) {
  std::string out = rule.name + ":";
  if (!rule.vars.empty()) {
    out += " [";
    for (std::size_t i = 0; i < rule.vars.size(); ++i) out += (i ? ", " : "") + rule.vars[i];
    out += "]";
  }
  for (const Fact& c : rule.conditions) out += " " + toString(c);
  out += " ->";
  for (const Fact& e : rule.effects) out += " " + toString(e);
  if (rule.maxFires) out += " (max_fires " + std::to_string(*rule.maxFires) + ")";
  return out;
}

}  // namespace relact::internal
