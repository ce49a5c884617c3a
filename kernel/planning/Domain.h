#pragma once
// A RAP domain in the original `.g` format of FOL_World (docs/planning.md): symbols, the start
// state, world rules (forward-chained after every step, possibly stochastic), decision rules (the
// agent's choices), reward trees and the world's parameters. Symbols are interned ids.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "relational/SymbolTable.h"

namespace relact::internal {

/// A symbol of a literal: a constant (a SymbolId) or a rule variable (its index).
struct Term {
  bool variable = false;
  std::uint32_t id = 0;
};

/// How a go-fact's time-to-go is drawn at each WAIT: fixed (its value), normal around the value
/// (truncated at 0), or uniform on [value + low, value + high] (from `{ min= max= }`).
struct DurationModel {
  enum class Kind { Fixed, Normal, Uniform };
  Kind kind = Kind::Fixed;
  double sd = 0;
  double low = 0;
  double high = 0;
};

struct Literal {
  std::vector<Term> terms;
  /// Condition: no matching fact; effect: remove.
  bool negated = false;
  /// Condition: the fact's value must equal it; effect: the value to set (a go-fact's time).
  std::optional<double> value;
  /// Effect only: index into Domain::durations (0: fixed).
  std::uint32_t duration = 0;
  int line = 0;
  int column = 0;
};

struct DomainRule {
  std::string name;
  std::vector<std::string> variables;
  std::vector<Literal> conditions;
  /// One block: deterministic. Several: one is sampled with `probabilities`.
  std::vector<std::vector<Literal>> outcomes;
  std::vector<double> probabilities;
  int line = 0;
  int column = 0;

  bool stochastic() const { return outcomes.size() > 1; }
};

struct RewardLeaf {
  std::vector<std::string> variables;
  std::vector<Literal> conditions;
  double reward = 0;
};

/// The first leaf whose conditions hold pays weight · r.
struct RewardTree {
  std::vector<RewardLeaf> leaves;
  double weight = 1;
};

/// `FOL_World{ ... }`, with the original's defaults.
struct WorldParameters {
  bool hasWait = true;
  double gamma = 0.9;
  double stepCost = 0.1;
  double timeCost = 1;
  double deadEndCost = 100;
  int maxHorizon = 100;
};

struct Domain {
  std::string file;
  std::shared_ptr<SymbolTable> symbols = std::make_shared<SymbolTable>();
  /// Declared symbols (bare words), in order.
  std::vector<SymbolId> declared;
  /// Ground literals (no variables, not negated) of START_STATE.
  std::vector<Literal> startState;
  std::vector<DomainRule> worldRules;
  std::vector<DomainRule> decisionRules;
  std::vector<RewardTree> rewards;
  WorldParameters parameters;
  /// Index 0 is the fixed model.
  std::vector<DurationModel> durations{DurationModel{}};
  SymbolId terminate = kNoSymbol;
  SymbolId quit = kNoSymbol;

  const std::string& name(SymbolId id) const { return symbols->name(id); }
  bool hasStochasticDurations() const { return durations.size() > 1; }
};

}  // namespace relact::internal
