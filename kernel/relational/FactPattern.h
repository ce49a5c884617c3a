#pragma once
// A fact pattern, compiled once, matched the same way everywhere a pattern is written: the
// scenario's goal, fail and `when`, isTrue and query, the shell's filters, the share section's
// publish and subscribe lists (docs/facts-and-rules.md, "Patterns").
//
//   (on ?X ?X)          ?X binds; a repeated variable must stand for the same symbol
//   (on _ table)        _ matches any symbol, independently at each place
//   (pose objA){ z=0 }  a parameter given must be present with an equal value
//   (go reach a)=2.5    a value given must be equal
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "relational/ChangedFact.h"
#include "relational/Fact.h"

namespace relact::internal {

/// The symbols the variables of a match stand for, in the order the variables first appear.
using PatternBindings = std::vector<std::pair<std::string, std::string>>;

class FactPattern {
 public:
  /// A pattern that matches nothing (no tuple is empty).
  FactPattern() = default;
  /// Compiles `pattern`; its '!' is not part of the pattern (what a removal mark means is the
  /// reader's business). `variables` are further symbols that act as variables, as a rule's
  /// declared ones do.
  explicit FactPattern(const Fact& pattern, const std::vector<std::string>& variables = {});
  /// Whether a pattern (not yet compiled) can match a fact of this predicate: a cheap first
  /// test for a caller that sees many facts.
  static bool mayMatchPredicate(const Fact& pattern, std::string_view predicate);
  /// parseFact(text, source), compiled. InputError on malformed text.
  static FactPattern parse(std::string_view text, const std::string& source = "");

  /// Whether `fact` matches: same arity, every constant equal, every variable standing for one
  /// symbol, and every parameter and the value the pattern gives equal to the fact's.
  bool matches(const Fact& fact) const { return matchSymbols(fact.symbols) && matchExtras(fact); }
  /// The same for a change event; a constant predicate is compared before the fact is built.
  bool matches(const ChangedFact& fact) const;
  /// The same for a bare tuple (a fact without parameters or value).
  bool matches(const std::vector<std::string>& tuple) const;
  /// The bindings of the variables when `fact` matches.
  std::optional<PatternBindings> match(const Fact& fact) const;

  /// Whether some fact can match this pattern and also `other` (a written fact whose variables
  /// a rule binds at run time): the two tuples unify. Parameters and values are not compared.
  bool canUnify(const FactPattern& other) const;

  std::size_t arity() const { return terms_.size(); }
  /// The constant predicate, or nullptr when the first place is a variable or `_`.
  const std::string* predicate() const;
  /// True when some place is a variable or `_` (the pattern is not one tuple).
  bool hasVariables() const { return variableCount_ > 0 || wildcards_; }
  /// Each place: a constant (`symbol` is it), a variable (`variable` is its index, `symbol`
  /// its name) or `_` (`variable` is kAny).
  struct Term {
    static constexpr int kConstant = -1;
    static constexpr int kAny = -2;
    std::string symbol;
    int variable = kConstant;
  };
  const std::vector<Term>& terms() const { return terms_; }
  std::size_t variableCount() const { return variableCount_; }
  /// The first place that holds the same variable as `place` (`place` itself for a constant,
  /// `_` or a variable's first occurrence).
  std::size_t firstPlaceOf(std::size_t place) const { return firstPlace_[place]; }
  /// True when the pattern gives parameters or a value (a bare tuple then never matches).
  bool hasExtras() const { return fact_.value.has_value() || !fact_.params.empty(); }
  /// The pattern as it was written (its tuple, parameters and value), for messages.
  const Fact& fact() const { return fact_; }

 private:
  bool matchSymbols(const std::vector<std::string>& symbols) const;
  bool matchExtras(const Fact& fact) const;

  Fact fact_;
  std::vector<Term> terms_;
  // Per place, the first place of the same variable (itself for all others): a repeated variable
  // is checked by one comparison, without a binding table.
  std::vector<std::size_t> firstPlace_;
  std::size_t variableCount_ = 0;
  bool wildcards_ = false;
};

/// True for a symbol that is a named variable in a pattern: `?` followed by a name.
bool isPatternVariable(std::string_view symbol);

}  // namespace relact::internal
