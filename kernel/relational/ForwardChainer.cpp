#include "relational/ForwardChainer.h"

#include <algorithm>

#include "relational/TupleTable.h"

namespace relact::internal {

namespace {

std::uint64_t predicateKey(SymbolId predicate, std::uint32_t arity) {
  return std::uint64_t{predicate} << 32 | arity;
}

std::uint64_t hashBinding(std::uint32_t rule, const SymbolId* binding, std::uint32_t size) {
  std::uint64_t hash = 0x9e3779b97f4a7c15ull * (rule + 1);
  for (std::uint32_t i = 0; i < size; ++i) hash = (hash ^ binding[i]) * 0xff51afd7ed558ccdull;
  return hash ^ (hash >> 31);
}

}  // namespace

ForwardChainer::ForwardChainer(RuleSet rules, int maxIterations)
    : rules_(std::move(rules)), maxIterations_(maxIterations), fires_(rules_.size(), 0) {
  for (std::uint32_t r = 0; r < rules_.size(); ++r)
    if (rules_.rules()[r].maxFires) cappedRules_.push_back(r);
}

void ForwardChainer::reset() {
  std::fill(fires_.begin(), fires_.end(), 0);
  compiledFor_ = 0;
}

// ---- Compilation ----------------------------------------------------------------------------

ForwardChainer::Pattern ForwardChainer::compilePattern(const Fact& fact, const Rule& rule,
                                                       RelationalState& state) const {
  Pattern pattern;
  for (const std::string& symbol : fact.symbols) {
    auto var = std::find(rule.vars.begin(), rule.vars.end(), symbol);
    if (var != rule.vars.end())
      pattern.terms.push_back({true, static_cast<std::uint32_t>(var - rule.vars.begin())});
    else
      pattern.terms.push_back({false, state.intern(symbol)});
  }
  return pattern;
}

std::vector<std::uint32_t> ForwardChainer::joinOrder(const CompiledRule& rule,
                                                     std::vector<bool> bound,
                                                     std::int64_t skip) const {
  // Greedy: next the condition with most bound positions, so each join step walks a small
  // index bucket (or is a single hash lookup when fully bound).
  std::vector<std::uint32_t> remaining, order;
  for (std::uint32_t i = 0; i < rule.positive.size(); ++i)
    if (i != skip) remaining.push_back(i);
  while (!remaining.empty()) {
    auto score = [&](std::uint32_t c) {
      int s = 0;
      for (const Term& t : rule.positive[c].terms) s += !t.isVariable || bound[t.value];
      return s == static_cast<int>(rule.positive[c].terms.size()) ? 1000 : s;
    };
    auto best =
        std::max_element(remaining.begin(), remaining.end(),
                         [&](std::uint32_t a, std::uint32_t b) { return score(a) < score(b); });
    order.push_back(*best);
    for (const Term& t : rule.positive[*best].terms)
      if (t.isVariable) bound[t.value] = true;
    remaining.erase(best);
  }
  return order;
}

void ForwardChainer::indexCondition(
    std::unordered_map<std::uint64_t, std::vector<ConditionRef>>& index,
    std::vector<ConditionRef>& anyPredicate, const Pattern& pattern, ConditionRef ref) {
  const Term& head = pattern.terms.front();
  if (head.isVariable)
    anyPredicate.push_back(ref);
  else
    index[predicateKey(head.value, static_cast<std::uint32_t>(pattern.terms.size()))].push_back(
        ref);
}

void ForwardChainer::compile(RelationalState& state) {
  compiled_.clear();
  positiveIndex_.clear();
  negativeIndex_.clear();
  positiveAnyPredicate_.clear();
  negativeAnyPredicate_.clear();
  std::size_t deepest = 0;
  for (const Rule& rule : rules_) {
    CompiledRule c;
    c.variableCount = static_cast<std::uint32_t>(rule.vars.size());
    for (const Fact& condition : rule.conditions)
      (condition.negated ? c.negative : c.positive)
          .push_back(compilePattern(condition, rule, state));
    for (const Fact& effect : rule.effects)
      c.effects.push_back(
          {compilePattern(effect, rule, state), effect.negated, effect.params, effect.value});
    c.rangeRestricted.assign(c.variableCount, false);
    for (const Pattern& p : c.positive)
      for (const Term& t : p.terms)
        if (t.isVariable) c.rangeRestricted[t.value] = true;
    auto varsOf = [&](const Pattern& p, bool restrictedOnly) {
      std::vector<bool> bound(c.variableCount, false);
      for (const Term& t : p.terms)
        if (t.isVariable && (!restrictedOnly || c.rangeRestricted[t.value])) bound[t.value] = true;
      return bound;
    };
    for (std::uint32_t k = 0; k < c.positive.size(); ++k)
      c.orderAfterPositive.push_back(joinOrder(c, varsOf(c.positive[k], false), k));
    for (std::uint32_t k = 0; k < c.negative.size(); ++k)
      c.orderAfterNegative.push_back(joinOrder(c, varsOf(c.negative[k], true), -1));
    deepest = std::max(deepest, c.positive.size());
    compiled_.push_back(std::move(c));
  }
  for (std::uint32_t r = 0; r < compiled_.size(); ++r) {
    for (std::uint32_t k = 0; k < compiled_[r].positive.size(); ++k)
      indexCondition(positiveIndex_, positiveAnyPredicate_, compiled_[r].positive[k], {r, k});
    for (std::uint32_t k = 0; k < compiled_[r].negative.size(); ++k)
      indexCondition(negativeIndex_, negativeAnyPredicate_, compiled_[r].negative[k], {r, k});
  }
  scratch_.assign(deepest + 1, {});
  bindingStack_.assign(deepest + 2, {});
  compiledFor_ = state.identity();
}

// ---- Matching -------------------------------------------------------------------------------

bool ForwardChainer::unify(const Pattern& pattern, IdSpan tuple, Binding& binding) const {
  if (pattern.terms.size() != tuple.size) return false;
  for (std::uint32_t i = 0; i < tuple.size; ++i) {
    const Term& t = pattern.terms[i];
    if (!t.isVariable) {
      if (t.value != tuple.data[i]) return false;
    } else if (binding[t.value] == kNoSymbol) {
      binding[t.value] = tuple.data[i];
    } else if (binding[t.value] != tuple.data[i]) {
      return false;
    }
  }
  return true;
}

bool ForwardChainer::anyMatch(const RelationalState& state, const Pattern& pattern,
                              const SymbolId* binding, std::uint32_t size) const {
  std::vector<SymbolId> ids;
  ids.reserve(pattern.terms.size());
  bool repeatedFree = false;
  for (const Term& t : pattern.terms) {
    SymbolId id = t.isVariable ? binding[t.value] : t.value;
    if (t.isVariable && id == kNoSymbol)
      for (const Term& u : pattern.terms)
        repeatedFree |= &u != &t && u.isVariable && u.value == t.value;
    ids.push_back(id);
  }
  bool found = false;
  state.forEachCandidate(ids.data(), static_cast<std::uint32_t>(ids.size()),
                         [&](RelationalState::SlotId slot) {
                           if (repeatedFree) {
                             Binding local(binding, binding + size);
                             if (!unify(pattern, state.tupleOf(slot), local)) return true;
                           }
                           found = true;
                           return false;
                         });
  return found;
}

bool ForwardChainer::holds(const RelationalState& state, const CompiledRule& rule,
                           const SymbolId* binding, bool checkPositive, bool checkNegative) {
  std::vector<SymbolId>& ids = effectIds_;
  for (std::size_t i = 0; checkPositive && i < rule.positive.size(); ++i) {
    const Pattern& p = rule.positive[i];
    ids.clear();
    for (const Term& t : p.terms) ids.push_back(t.isVariable ? binding[t.value] : t.value);
    if (state.findSlot({ids.data(), static_cast<std::uint32_t>(ids.size())}) ==
        RelationalState::kNoSlot)
      return false;
  }
  if (checkNegative)
    for (const Pattern& p : rule.negative)
      if (anyMatch(state, p, binding, rule.variableCount)) return false;
  return true;
}

void ForwardChainer::emit(std::uint32_t rule, const Binding& binding, bool dedup) {
  auto size = static_cast<std::uint32_t>(binding.size());
  if (dedup || !dedup_.empty()) {
    std::uint64_t hash = hashBinding(rule, binding.data(), size);
    auto& sameHash = dedup_[hash];
    for (std::uint32_t a : sameHash) {
      const auto& [otherRule, offset] = activations_[a];
      if (otherRule == rule &&
          std::equal(binding.begin(), binding.end(), activationBindings_.begin() + offset))
        return;
    }
    if (dedup) sameHash.push_back(static_cast<std::uint32_t>(activations_.size()));
  }
  activations_.emplace_back(rule, static_cast<std::uint32_t>(activationBindings_.size()));
  activationBindings_.insert(activationBindings_.end(), binding.begin(), binding.end());
}

void ForwardChainer::join(const RelationalState& state, const Seed& seed,
                          const std::vector<std::uint32_t>& order, std::size_t depth,
                          Binding& binding, bool dedup) {
  const CompiledRule& rule = compiled_[seed.rule];
  if (depth == order.size()) {
    for (const Pattern& p : rule.negative)
      if (anyMatch(state, p, binding.data(), rule.variableCount)) return;
    emit(seed.rule, binding, dedup);
    return;
  }
  std::uint32_t condition = order[depth];
  const Pattern& pattern = rule.positive[condition];
  std::vector<SymbolId>& ids = scratch_[depth];
  ids.clear();
  for (const Term& t : pattern.terms) ids.push_back(t.isVariable ? binding[t.value] : t.value);
  Binding& next = bindingStack_[depth + 1];
  state.forEachCandidate(ids.data(), static_cast<std::uint32_t>(ids.size()),
                         [&](RelationalState::SlotId slot) {
                           // Semi-naive: each instance is found from exactly one of its facts,
                           // the newest, at the first condition that fact matches.
                           if (seed.seq != 0) {
                             std::uint64_t seq = state.seqOf(slot);
                             if (condition < seed.positive ? seq >= seed.seq : seq > seed.seq)
                               return true;
                           }
                           next = binding;
                           if (unify(pattern, state.tupleOf(slot), next))
                             join(state, seed, order, depth + 1, next, dedup);
                           return true;
                         });
}

void ForwardChainer::seedAdded(const RelationalState& state, RelationalState::SlotId slot,
                               std::uint64_t seq) {
  IdSpan tuple = state.tupleOf(slot);
  auto visit = [&](const ConditionRef& ref) {
    const CompiledRule& rule = compiled_[ref.rule];
    Binding& binding = bindingStack_[0];
    binding.assign(rule.variableCount, kNoSymbol);
    if (!unify(rule.positive[ref.condition], tuple, binding)) return;
    join(state, {ref.rule, ref.condition, seq}, rule.orderAfterPositive[ref.condition], 0, binding,
         false);
  };
  if (auto it = positiveIndex_.find(predicateKey(tuple.data[0], tuple.size));
      it != positiveIndex_.end())
    for (const ConditionRef& ref : it->second) visit(ref);
  for (const ConditionRef& ref : positiveAnyPredicate_) visit(ref);
}

void ForwardChainer::seedRemoved(const RelationalState& state, IdSpan tuple) {
  auto visit = [&](const ConditionRef& ref) {
    const CompiledRule& rule = compiled_[ref.rule];
    Binding& binding = bindingStack_[0];
    binding.assign(rule.variableCount, kNoSymbol);
    if (!unify(rule.negative[ref.condition], tuple, binding)) return;
    // Existential variables (only in negated conditions) must stay free for the final check.
    for (std::uint32_t v = 0; v < rule.variableCount; ++v)
      if (!rule.rangeRestricted[v]) binding[v] = kNoSymbol;
    join(state, {ref.rule, -1, 0}, rule.orderAfterNegative[ref.condition], 0, binding, true);
  };
  if (auto it = negativeIndex_.find(predicateKey(tuple.data[0], tuple.size));
      it != negativeIndex_.end())
    for (const ConditionRef& ref : it->second) visit(ref);
  for (const ConditionRef& ref : negativeAnyPredicate_) visit(ref);
}

void ForwardChainer::seedUnconditioned(const RelationalState& state) {
  static const std::vector<std::uint32_t> kNoJoin;
  for (std::uint32_t r = 0; r < compiled_.size(); ++r) {
    if (!compiled_[r].positive.empty()) continue;
    Binding& binding = bindingStack_[0];
    binding.assign(compiled_[r].variableCount, kNoSymbol);
    join(state, {r, -1, 0}, kNoJoin, 0, binding, true);
  }
}

void ForwardChainer::collect(const RelationalState& state, const Journal& journal) {
  activations_.clear();
  activationBindings_.clear();
  dedup_.clear();
  // Removals first: their activations are deduplicated, and added seeds check against them.
  for (const JournalEntry& entry : journal.entries)
    if (entry.op == ChangeOp::Remove)
      seedRemoved(state, {journal.ids.data() + entry.slot, entry.arity});
  for (const JournalEntry& entry : journal.entries)
    if (entry.op == ChangeOp::Add && state.seqOf(entry.slot) == entry.seq)
      seedAdded(state, entry.slot, entry.seq);
}

// ---- Firing ---------------------------------------------------------------------------------

void ForwardChainer::prefetchEffects(const RelationalState& state, std::size_t a) {
  const auto& [r, offset] = activations_[a];
  const SymbolId* binding = activationBindings_.data() + offset;
  for (const Effect& effect : compiled_[r].effects) {
    prefetchIds_.clear();
    for (const Term& t : effect.pattern.terms)
      prefetchIds_.push_back(t.isVariable ? binding[t.value] : t.value);
    state.prefetch({prefetchIds_.data(), static_cast<std::uint32_t>(prefetchIds_.size())});
  }
}

int ForwardChainer::fire(RelationalState& state, std::vector<std::string>& firedRules) {
  std::stable_sort(activations_.begin(), activations_.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  int firings = 0;
  bool removed = false, added = false;
  std::vector<SymbolId> ids;
  // Each effect probes a random cell of a table of ~10^6 cells; loading it a few activations
  // ahead overlaps those cache misses instead of taking them one after the other.
  constexpr std::size_t kLookahead = 8;
  for (std::size_t a = 0; a < activations_.size(); ++a) {
    if (a + kLookahead < activations_.size()) prefetchEffects(state, a + kLookahead);
    const auto& [r, offset] = activations_[a];
    const CompiledRule& rule = compiled_[r];
    const Rule& source = rules_.rules()[r];
    if (source.maxFires && fires_[r] >= *source.maxFires) continue;
    const SymbolId* binding = activationBindings_.data() + offset;
    if (!holds(state, rule, binding, removed, added)) continue;  // an earlier firing undid it
    for (const Effect& effect : rule.effects) {
      ids.clear();
      for (const Term& t : effect.pattern.terms)
        ids.push_back(t.isVariable ? binding[t.value] : t.value);
      IdSpan tuple{ids.data(), static_cast<std::uint32_t>(ids.size())};
      if (effect.remove)
        removed |= state.removeTuple(tuple);
      else
        added |= state.addTuple(tuple, effect.params, effect.value);
    }
    ++fires_[r];
    ++firings;
    if (firedRules.empty() || firedRules.back() != source.name)
      if (std::find(firedRules.begin(), firedRules.end(), source.name) == firedRules.end())
        firedRules.push_back(source.name);
  }
  return firings;
}

std::uint64_t ForwardChainer::configurationHash(const RelationalState& state) const {
  // The next step matches exactly the removed tuples and the added slots still live (collect()),
  // so those, in order, are the pending part of the configuration.
  std::uint64_t hash = state.tupleSetHash();
  auto mix = [&hash](std::uint64_t term) { hash = (hash ^ term) * 0xff51afd7ed558ccdull; };
  for (const JournalEntry& entry : journal_.entries) {
    if (entry.op == ChangeOp::Remove)
      mix(~hashTuple({journal_.ids.data() + entry.slot, entry.arity}));
    else if (state.seqOf(entry.slot) == entry.seq)
      mix(hashTuple(state.tupleOf(entry.slot)));
  }
  for (std::uint32_t r : cappedRules_) mix(std::uint64_t{r} << 32 | std::uint32_t(fires_[r]));
  return hash ^ (hash >> 29);
}

void ForwardChainer::reportBound(RelationalState& state, std::string reason,
                                 const std::vector<std::string>& firedRules, ChainResult& result) {
  result.fixpoint = false;
  result.error = "ForwardChainer::run: no fixpoint: " + std::move(reason) + ":";
  for (const std::string& name : firedRules) result.error += " " + name;
  // Drop the pending changes so that the oscillation stops until the state changes again.
  journal_.clear();
  Journal discarded;
  state.takeJournal(discarded);
  Fact error;
  error.symbols = {"error", "rules"};
  error.params.set("msg", result.error);
  state.add(error);
}

ChainResult ForwardChainer::run(RelationalState& state) {
  ChainResult result;
  bool fresh = compiledFor_ != state.identity() || !state.journaling();
  if (fresh) {
    compile(state);
    state.setJournaling(false);  // drops what an earlier chainer left
    state.setJournaling(true);
    journal_.clear();
    for (RelationalState::SlotId slot : state.slotsInOrder())
      journal_.entries.push_back(
          {ChangeOp::Add, slot, state.tupleOf(slot).size, state.seqOf(slot)});
  } else {
    state.takeJournal(journal_);
  }
  // Rules cannot make up symbols, so a run has finitely many configurations and one that does
  // not terminate must revisit one: that, not the depth of a derivation, is what stops it.
  CycleDetector cycle;
  std::vector<std::string> firedRules;  // since the start, or since a loop became likely
  while (fresh || !journal_.empty()) {
    if (maxIterations_ > 0 && result.iterations >= maxIterations_) {
      reportBound(state,
                  "the cap of " + std::to_string(maxIterations_) +
                      " iterations (kernel.max_chain_iterations) was reached; rules that fired",
                  firedRules, result);
      return result;
    }
    ++result.iterations;
    collect(state, journal_);
    if (fresh) seedUnconditioned(state);
    fresh = false;
    result.firings += fire(state, firedRules);
    state.takeJournal(journal_);
    if (journal_.empty()) break;
    CycleDetector::Verdict verdict = cycle.observe(configurationHash(state));
    if (verdict == CycleDetector::Verdict::Candidate) {
      firedRules.clear();  // from here, the rules of one period
    } else if (verdict == CycleDetector::Verdict::Cycle) {
      reportBound(state,
                  "the rules loop, the same state recurs every " + std::to_string(cycle.period()) +
                      " iterations (seen after " + std::to_string(result.iterations) +
                      "); rules in the loop",
                  firedRules, result);
      return result;
    }
  }
  return result;
}

}  // namespace relact::internal
