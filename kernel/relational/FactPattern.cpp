#include "relational/FactPattern.h"

#include <algorithm>

#include "relational/FactParser.h"

namespace relact::internal {

bool isPatternVariable(std::string_view symbol) {
  return symbol.size() > 1 && symbol[0] == '?';
}

namespace {

/// `_`, and a bare `?`: a place that matches any symbol and binds nothing.
bool isAnySymbol(std::string_view symbol) {
  return symbol == "_" || symbol == "?";
}

}  // namespace

FactPattern::FactPattern(const Fact& pattern, const std::vector<std::string>& variables)
    : fact_(pattern) {
  fact_.negated = false;
  std::vector<std::string> names;  // of the variables, by index
  for (std::size_t i = 0; i < pattern.symbols.size(); ++i) {
    const std::string& symbol = pattern.symbols[i];
    Term term{symbol, Term::kConstant};
    std::size_t first = i;
    if (isAnySymbol(symbol)) {
      term.variable = Term::kAny;
      wildcards_ = true;
    } else if (isPatternVariable(symbol) ||
               std::find(variables.begin(), variables.end(), symbol) != variables.end()) {
      auto known = std::find(names.begin(), names.end(), symbol);
      term.variable = static_cast<int>(known - names.begin());
      if (known == names.end()) {
        names.push_back(symbol);
      } else {
        for (std::size_t j = 0; j < i; ++j)
          if (terms_[j].variable == term.variable) {
            first = j;
            break;
          }
      }
    }
    terms_.push_back(std::move(term));
    firstPlace_.push_back(first);
  }
  variableCount_ = names.size();
}

FactPattern FactPattern::parse(std::string_view text, const std::string& source) {
  return FactPattern(parseFact(text, source));
}

bool FactPattern::mayMatchPredicate(const Fact& pattern, std::string_view predicate) {
  if (pattern.symbols.empty()) return false;
  const std::string& head = pattern.symbols.front();
  return head == predicate || isAnySymbol(head) || isPatternVariable(head);
}

const std::string* FactPattern::predicate() const {
  if (terms_.empty() || terms_.front().variable != Term::kConstant) return nullptr;
  return &terms_.front().symbol;
}

bool FactPattern::matchSymbols(const std::vector<std::string>& symbols) const {
  if (terms_.empty() || symbols.size() != terms_.size()) return false;
  for (std::size_t i = 0; i < terms_.size(); ++i) {
    const Term& term = terms_[i];
    if (term.variable == Term::kConstant) {
      if (term.symbol != symbols[i]) return false;
    } else if (firstPlace_[i] != i && symbols[firstPlace_[i]] != symbols[i]) {
      return false;
    }
  }
  return true;
}

bool FactPattern::matchExtras(const Fact& fact) const {
  if (fact_.value && fact.value != fact_.value) return false;
  for (const auto& [key, wanted] : fact_.params.values()) {
    const relact::ParamValue* given = fact.params.find(key);
    if (!given || !(*given == wanted)) return false;
  }
  return true;
}

std::optional<PatternBindings> FactPattern::match(const Fact& fact) const {
  if (!matchSymbols(fact.symbols) || !matchExtras(fact)) return std::nullopt;
  PatternBindings bindings;
  for (std::size_t i = 0; i < terms_.size(); ++i)
    if (terms_[i].variable >= 0 && firstPlace_[i] == i)
      bindings.emplace_back(terms_[i].symbol, fact.symbols[i]);
  return bindings;
}

bool FactPattern::matches(const ChangedFact& fact) const {
  // A rule run hands out 10^5 events per tick; most differ in the predicate, and comparing it
  // does not build the fact.
  if (const std::string* p = predicate(); p && *p != fact.predicate()) return false;
  return matches(fact.get());
}

bool FactPattern::matches(const std::vector<std::string>& tuple) const {
  return matchSymbols(tuple) && !fact_.value && fact_.params.empty();
}

bool FactPattern::canUnify(const FactPattern& other) const {
  if (terms_.empty() || arity() != other.arity()) return false;
  // Union-find over the variables of both patterns (this one's first), each class bound to at
  // most one constant.
  const std::size_t offset = variableCount_;
  std::vector<std::size_t> parent(offset + other.variableCount_);
  for (std::size_t v = 0; v < parent.size(); ++v) parent[v] = v;
  std::vector<const std::string*> constant(parent.size(), nullptr);
  auto root = [&](std::size_t v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  auto bind = [&](std::size_t v, const std::string& symbol) {
    v = root(v);
    if (constant[v] && *constant[v] != symbol) return false;
    constant[v] = &symbol;
    return true;
  };
  for (std::size_t i = 0; i < arity(); ++i) {
    const Term& a = terms_[i];
    const Term& b = other.terms_[i];
    if (a.variable == Term::kAny || b.variable == Term::kAny) continue;
    if (a.variable == Term::kConstant && b.variable == Term::kConstant) {
      if (a.symbol != b.symbol) return false;
    } else if (a.variable == Term::kConstant) {
      if (!bind(offset + b.variable, a.symbol)) return false;
    } else if (b.variable == Term::kConstant) {
      if (!bind(a.variable, b.symbol)) return false;
    } else {
      std::size_t ra = root(a.variable), rb = root(offset + b.variable);
      if (ra == rb) continue;
      if (constant[ra] && constant[rb] && *constant[ra] != *constant[rb]) return false;
      if (!constant[ra]) constant[ra] = constant[rb];
      parent[rb] = ra;
    }
  }
  return true;
}

}  // namespace relact::internal
