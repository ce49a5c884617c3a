#pragma once
// Forward chaining of a rule set over the relational state to a fixpoint (docs/facts-and-rules.md).
//
// Evaluation is semi-naive and incremental: each step matches the rules only against the
// facts added or removed since the previous step (the state's journal), joining the other
// conditions through the state's indexes. A rule instance (rule plus binding) therefore fires
// once when its condition becomes true — by a fact added for a positive condition, or removed
// for a negated one — and again only after it became false and then true again (refraction),
// across run() calls as well. Within a step, instances fire in rule order, each re-checked
// just before it fires, since an earlier firing may have made it false.
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "relational/CycleDetector.h"
#include "relational/RelationalState.h"
#include "relational/RuleSet.h"

namespace relact::internal {

struct ChainResult {
  bool fixpoint = true;
  /// Chaining steps taken (each matches the changes of the step before).
  int iterations = 0;
  int firings = 0;
  /// Set when the run looped or hit the cap; the state then holds `(error rules){ msg="..." }`.
  std::string error;
};

class ForwardChainer {
 public:
  /// A run() that loops — its state and pending changes recur, so it would never reach a
  /// fixpoint — is stopped and reported, however deep the derivation before the loop.
  /// `maxIterations` > 0 also caps the chaining steps of one run(); 0: no cap.
  explicit ForwardChainer(RuleSet rules, int maxIterations = 0);

  /// Chains to a fixpoint from the changes since the previous run() (from all facts on the first
  /// run or after reset()). One chainer per state: it consumes the state's journal.
  ChainResult run(RelationalState& state);
  /// Forgets refraction and max_fires counts: the next run() starts afresh from all facts.
  void reset();

  const RuleSet& rules() const { return rules_; }
  /// Firings of each rule since the last reset(), in rule order.
  const std::vector<int>& fireCounts() const { return fires_; }

 private:
  struct Term {
    bool isVariable;
    std::uint32_t value;  // a SymbolId, or a variable index
  };
  struct Pattern {
    std::vector<Term> terms;
  };
  struct Effect {
    Pattern pattern;
    bool remove;
    relact::Params params;
    std::optional<double> value;
  };
  struct CompiledRule {
    std::vector<Pattern> positive;
    std::vector<Pattern> negative;
    std::vector<Effect> effects;
    std::uint32_t variableCount = 0;
    std::vector<bool> rangeRestricted;  // variable bound by a positive condition
    std::vector<std::vector<std::uint32_t>> orderAfterPositive;  // join order per seed
    std::vector<std::vector<std::uint32_t>> orderAfterNegative;
  };
  struct ConditionRef {
    std::uint32_t rule;
    std::uint32_t condition;
  };
  /// A match in progress: the binding, and the semi-naive constraint of an added seed fact.
  struct Seed {
    std::uint32_t rule;
    std::int64_t positive;  // seed's positive condition index, or -1
    std::uint64_t seq;      // the seed fact's sequence number (0: no constraint)
  };
  using Binding = std::vector<SymbolId>;

  void compile(RelationalState& state);
  Pattern compilePattern(const Fact& fact, const Rule& rule, RelationalState& state) const;
  std::vector<std::uint32_t> joinOrder(const CompiledRule& rule, std::vector<bool> bound,
                                       std::int64_t skip) const;
  void indexCondition(std::unordered_map<std::uint64_t, std::vector<ConditionRef>>& index,
                      std::vector<ConditionRef>& anyPredicate, const Pattern& pattern,
                      ConditionRef ref);

  void collect(const RelationalState& state, const Journal& journal);
  void seedAdded(const RelationalState& state, RelationalState::SlotId slot, std::uint64_t seq);
  void seedRemoved(const RelationalState& state, IdSpan tuple);
  void seedUnconditioned(const RelationalState& state);
  void join(const RelationalState& state, const Seed& seed, const std::vector<std::uint32_t>& order,
            std::size_t depth, Binding& binding, bool dedup);
  bool unify(const Pattern& pattern, IdSpan tuple, Binding& binding) const;
  bool anyMatch(const RelationalState& state, const Pattern& pattern, const SymbolId* binding,
                std::uint32_t size) const;
  /// Whether the instance still holds; positives are checked only if something was removed
  /// and negatives only if something was added since the step's matching.
  bool holds(const RelationalState& state, const CompiledRule& rule, const SymbolId* binding,
             bool checkPositive, bool checkNegative);
  void emit(std::uint32_t rule, const Binding& binding, bool dedup);
  int fire(RelationalState& state, std::vector<std::string>& firedRules);
  /// Loads the tuple-table cells that activation `a`'s effects will probe.
  void prefetchEffects(const RelationalState& state, std::size_t a);
  /// Hash of what decides the next step: the set of tuples, the pending changes (in order) and
  /// the firing counts of rules with max_fires.
  std::uint64_t configurationHash(const RelationalState& state) const;
  void reportBound(RelationalState& state, std::string reason,
                   const std::vector<std::string>& firedRules, ChainResult& result);

  RuleSet rules_;
  int maxIterations_;
  std::vector<int> fires_;
  std::uint64_t compiledFor_ = 0;  // identity of the state the rules were compiled against
  std::vector<CompiledRule> compiled_;
  std::vector<std::uint32_t> cappedRules_;  // rules with max_fires
  // Conditions by (predicate << 32 | arity); conditions whose predicate is a variable apart.
  std::unordered_map<std::uint64_t, std::vector<ConditionRef>> positiveIndex_, negativeIndex_;
  std::vector<ConditionRef> positiveAnyPredicate_, negativeAnyPredicate_;
  // Activations of the current step: rule and offset of its binding in activationBindings_.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> activations_;
  std::vector<SymbolId> activationBindings_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> dedup_;  // hash -> activations
  std::vector<std::vector<SymbolId>> scratch_;                           // per join depth
  std::vector<Binding> bindingStack_;                                    // per join depth
  std::vector<SymbolId> effectIds_;
  std::vector<SymbolId> prefetchIds_;
  Journal journal_;
};

}  // namespace relact::internal
