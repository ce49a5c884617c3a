#include "planning/RapSimulator.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "relational/Fact.h"

namespace relact::internal {

namespace {

constexpr int kMaxChainingRounds = 1000;
constexpr double kTimeEpsilon = 1e-9;

}  // namespace

bool operator==(const Decision& a, const Decision& b) {
  return a.rule == b.rule && a.binding == b.binding;
}

std::uint32_t RandomChance::choose(const std::vector<double>& probabilities) {
  double u = random_.uniform(), sum = 0;
  for (std::uint32_t i = 0; i + 1 < probabilities.size(); ++i) {
    sum += probabilities[i];
    if (u < sum) return i;
  }
  return static_cast<std::uint32_t>(probabilities.size() - 1);
}

double RandomChance::duration(const DurationModel& model, double mean) {
  switch (model.kind) {
    case DurationModel::Kind::Normal:
      return std::max(0.0, mean + model.sd * random_.normal());
    case DurationModel::Kind::Uniform:
      return std::max(0.0, mean + model.low + (model.high - model.low) * random_.uniform());
    default:
      return mean;
  }
}

RapSimulator::RapSimulator(std::shared_ptr<const Domain> domain) : domain_(std::move(domain)) {
  for (const DomainRule& rule : domain_->worldRules) {
    worldConditions_.push_back(compile(rule.conditions, rule.variables.size()));
    worldProbabilities_.push_back(rule.probabilities);
  }
  for (const DomainRule& rule : domain_->decisionRules)
    decisionConditions_.push_back(compile(rule.conditions, rule.variables.size()));
  for (const RewardTree& tree : domain_->rewards) {
    rewardConditions_.emplace_back();
    for (const RewardLeaf& leaf : tree.leaves)
      rewardConditions_.back().push_back(compile(leaf.conditions, leaf.variables.size()));
  }
}

void RapSimulator::setOutcomeProbabilities(std::uint32_t rule, std::vector<double> probabilities) {
  if (rule >= worldProbabilities_.size() ||
      probabilities.size() != worldProbabilities_[rule].size())
    throw std::invalid_argument("RapSimulator::setOutcomeProbabilities: rule " +
                                std::to_string(rule) + " has no such outcomes");
  worldProbabilities_[rule] = std::move(probabilities);
}

RapSimulator::CompiledConditions RapSimulator::compile(const std::vector<Literal>& conditions,
                                                       std::size_t variables) const {
  CompiledConditions c;
  c.variables = static_cast<std::uint32_t>(variables);
  std::vector<bool> bound(variables, false);
  for (const Literal& literal : conditions) {
    (literal.negated ? c.negative : c.positive).push_back(&literal);
    if (!literal.negated)
      for (const Term& t : literal.terms)
        if (t.variable) bound[t.id] = true;
  }
  c.existential.resize(variables);
  for (std::size_t v = 0; v < variables; ++v) c.existential[v] = !bound[v];
  // Join the literals with most constants first: fewer candidates to walk.
  std::stable_sort(c.positive.begin(), c.positive.end(), [](const Literal* a, const Literal* b) {
    auto constants = [](const Literal* l) {
      return std::count_if(l->terms.begin(), l->terms.end(), [](const Term& t) {
        return !t.variable;
      });
    };
    return constants(a) > constants(b);
  });
  return c;
}

// ---- Matching -------------------------------------------------------------------------------

bool RapSimulator::valueMatches(const Literal& literal, const StateEntry& entry) const {
  if (!literal.value) return true;  // a plain literal matches a valued fact too
  return entry.hasValue() && std::fabs(entry.value - *literal.value) <= kTimeEpsilon;
}

bool RapSimulator::unify(const Literal& literal, AtomId atom, Binding& binding,
                         const std::vector<bool>* injectiveOver, BoundList& newlyBound) const {
  std::uint32_t arity = atoms_.arity(atom);
  if (arity != literal.terms.size()) return false;
  const SymbolId* ids = atoms_.ids(atom);
  std::uint32_t mark = newlyBound.size;
  auto undo = [&] {
    for (std::uint32_t i = mark; i < newlyBound.size; ++i) binding[newlyBound.items[i]] = kNoSymbol;
    newlyBound.size = mark;
    return false;
  };
  for (std::uint32_t i = 0; i < arity; ++i) {
    const Term& t = literal.terms[i];
    if (!t.variable) {
      if (t.id != ids[i]) return undo();
      continue;
    }
    if (binding[t.id] != kNoSymbol) {
      if (binding[t.id] != ids[i]) return undo();
      continue;
    }
    if (injectiveOver) {
      // Injective: two variables never take the same constant.
      for (std::size_t v = 0; v < binding.size(); ++v)
        if (binding[v] == ids[i] && !(*injectiveOver)[v]) return undo();
    }
    binding[t.id] = ids[i];
    newlyBound.push(t.id);
  }
  return true;
}

AtomId RapSimulator::ground(const Literal& literal, const Binding& binding) {
  scratchIds_.clear();
  for (const Term& t : literal.terms) scratchIds_.push_back(t.variable ? binding[t.id] : t.id);
  return atoms_.intern(scratchIds_.data(), static_cast<std::uint32_t>(scratchIds_.size()));
}

bool RapSimulator::negativesHold(const PlanningState& state, const CompiledConditions& c,
                                 Binding& binding) {
  BoundList newlyBound;
  for (const Literal* literal : c.negative) {
    bool ground = std::all_of(literal->terms.begin(), literal->terms.end(), [&](const Term& t) {
      return !t.variable || binding[t.id] != kNoSymbol;
    });
    if (ground) {
      const StateEntry* entry = state.find(this->ground(*literal, binding));
      if (entry && valueMatches(*literal, *entry)) return false;
      continue;
    }
    // Existential variables: "no fact matches for any value of them".
    for (const StateEntry& entry : state.entries) {
      newlyBound.size = 0;
      bool match = unify(*literal, entry.atom, binding, nullptr, newlyBound) &&
                   valueMatches(*literal, entry);
      for (std::uint32_t i = 0; i < newlyBound.size; ++i) binding[newlyBound.items[i]] = kNoSymbol;
      if (match) return false;
    }
  }
  return true;
}

template <class Visit>
bool RapSimulator::matchFrom(const PlanningState& state, const CompiledConditions& c,
                             std::size_t depth, Binding& binding, Visit& visit) {
  if (depth == c.positive.size()) return !negativesHold(state, c, binding) || visit(binding);
  const Literal& literal = *c.positive[depth];
  bool ground = std::all_of(literal.terms.begin(), literal.terms.end(), [&](const Term& t) {
    return !t.variable || binding[t.id] != kNoSymbol;
  });
  if (ground) {
    const StateEntry* entry = state.find(this->ground(literal, binding));
    if (!entry || !valueMatches(literal, *entry)) return true;
    return matchFrom(state, c, depth + 1, binding, visit);
  }
  BoundList newlyBound;
  for (std::size_t i = 0; i < state.entries.size(); ++i) {
    const StateEntry& entry = state.entries[i];
    newlyBound.size = 0;
    if (!unify(literal, entry.atom, binding, &c.existential, newlyBound)) continue;
    bool more = !valueMatches(literal, entry) || matchFrom(state, c, depth + 1, binding, visit);
    for (std::uint32_t k = 0; k < newlyBound.size; ++k) binding[newlyBound.items[k]] = kNoSymbol;
    if (!more) return false;
  }
  return true;
}

template <class Visit>
void RapSimulator::forEachMatch(const PlanningState& state, const CompiledConditions& c,
                                Visit&& visit) {
  Binding binding(c.variables, kNoSymbol);
  matchFrom(state, c, 0, binding, visit);
}

bool RapSimulator::holds(const PlanningState& state, const CompiledConditions& c,
                         Binding& binding) {
  for (const Literal* literal : c.positive) {
    const StateEntry* entry = state.find(ground(*literal, binding));
    if (!entry || !valueMatches(*literal, *entry)) return false;
  }
  return negativesHold(state, c, binding);
}

// ---- Effects and chaining -------------------------------------------------------------------

bool RapSimulator::apply(PlanningState& state, const std::vector<Literal>& block,
                         const Binding& binding) {
  bool changed = false;
  for (const Literal& literal : block) {
    AtomId atom = ground(literal, binding);
    if (literal.negated)
      changed |= state.erase(atom);
    else
      changed |= state.set(atom, literal.value ? snapTime(*literal.value) : 0.0, literal.duration,
                           literal.value.has_value());
  }
  return changed;
}

bool RapSimulator::wouldChange(const PlanningState& state, const std::vector<Literal>& block,
                               const Binding& binding) {
  PlanningState copy = state;
  apply(copy, block, binding);
  return !(copy == state);
}

void RapSimulator::chain(PlanningState& state, Chance& chance,
                         std::vector<Observation>* observations) {
  // A stochastic instance is sampled at most once per step; a deterministic one fires whenever
  // its effects would change the state (the original's semantics: no refraction, so the result
  // depends on the state only, as a Markov step must).
  std::vector<std::pair<std::uint32_t, Binding>> sampled;
  Binding binding;
  for (int round = 0; round < kMaxChainingRounds; ++round) {
    bool changed = false;
    for (std::uint32_t r = 0; r < domain_->worldRules.size(); ++r) {
      const DomainRule& rule = domain_->worldRules[r];
      const CompiledConditions& c = worldConditions_[r];
      matches_.clear();
      std::size_t count = 0;
      forEachMatch(state, c, [&](const Binding& b) {
        matches_.insert(matches_.end(), b.begin(), b.end());
        ++count;
        return true;
      });
      for (std::size_t i = 0; i < count; ++i) {
        binding.assign(matches_.begin() + i * c.variables,
                       matches_.begin() + (i + 1) * c.variables);
        if (i > 0 && !holds(state, c, binding)) continue;  // an earlier firing falsified it
        if (!rule.stochastic()) {
          changed |= apply(state, rule.outcomes[0], binding);
          continue;
        }
        bool seen = std::any_of(sampled.begin(), sampled.end(), [&](const auto& s) {
          return s.first == r && s.second == binding;
        });
        if (seen) continue;
        bool effective = std::any_of(rule.outcomes.begin(), rule.outcomes.end(),
                                     [&](const auto& block) {
                                       return wouldChange(state, block, binding);
                                     });
        if (!effective) continue;
        std::uint32_t outcome = chance.choose(worldProbabilities_[r]);
        sampled.emplace_back(r, binding);
        changed |= apply(state, rule.outcomes[outcome], binding);
        if (observations) observations->push_back({false, r, outcome, binding});
      }
    }
    if (!changed) return;
  }
  throw std::runtime_error("domain " + domain_->file + ": the world rules found no fixpoint within " +
                           std::to_string(kMaxChainingRounds) +
                           " rounds (they keep changing the state)");
}

PlanningState RapSimulator::initialState(Chance& chance) {
  PlanningState state;
  Binding none;
  apply(state, domain_->startState, none);
  chain(state, chance, nullptr);
  return state;
}

void RapSimulator::decisions(const PlanningState& state, std::vector<Decision>& out) {
  out.clear();
  for (std::uint32_t r = 0; r < domain_->decisionRules.size(); ++r)
    forEachMatch(state, decisionConditions_[r], [&](const Binding& b) {
      out.push_back({r, b});
      return true;
    });
  if (domain_->parameters.hasWait &&
      std::any_of(state.entries.begin(), state.entries.end(),
                  [](const StateEntry& e) { return e.hasValue(); }))
    out.push_back(Decision{});
}

void RapSimulator::wait(PlanningState& state, Chance& chance, StepResult& result) {
  std::vector<std::pair<AtomId, double>> draws;  // each running action's time-to-go
  double shortest = std::numeric_limits<double>::infinity();
  for (const StateEntry& e : state.entries) {
    if (!e.hasValue()) continue;
    double tau = std::max(0.0, chance.duration(domain_->durations[e.duration], e.value));
    draws.emplace_back(e.atom, tau);
    shortest = std::min(shortest, tau);
  }
  if (draws.empty()) return;
  shortest = snapTime(shortest);
  for (const auto& [atom, tau] : draws) {
    if (tau <= shortest + kTimeEpsilon) {
      state.erase(atom);
      scratchIds_.assign(1, domain_->terminate);
      const SymbolId* ids = atoms_.ids(atom);
      scratchIds_.insert(scratchIds_.end(), ids, ids + atoms_.arity(atom));
      state.set(atoms_.intern(scratchIds_.data(), static_cast<std::uint32_t>(scratchIds_.size())),
                0, 0, false);
      result.terminated.push_back(atom);
    } else {
      StateEntry* entry = state.find(atom);
      entry->value = snapTime(std::max(0.0, entry->value - shortest));
    }
  }
  result.duration = shortest;
}

StepResult RapSimulator::step(PlanningState& state, const Decision& decision, Chance& chance,
                              int decisionsBefore, std::vector<Decision>& next) {
  StepResult result;
  if (decision.isWait()) {
    wait(state, chance, result);
  } else {
    const DomainRule& rule = domain_->decisionRules[decision.rule];
    std::uint32_t outcome = 0;
    if (rule.stochastic()) {
      outcome = chance.choose(rule.probabilities);
      result.observations.push_back({true, decision.rule, outcome, decision.binding});
    }
    apply(state, rule.outcomes[outcome], decision.binding);
  }
  chain(state, chance, &result.observations);
  const WorldParameters& p = domain_->parameters;
  result.reward = reward(state) - p.stepCost - result.duration * p.timeCost;
  SymbolId quit = domain_->quit;
  AtomId quitAtom = atoms_.find(&quit, 1);
  result.success = quitAtom != kNoAtom && state.find(quitAtom);
  next.clear();
  if (result.success) {
    result.terminal = true;
  } else if (decisionsBefore + 1 >= p.maxHorizon) {
    result.terminal = result.deadEnd = true;
  } else {
    decisions(state, next);
    result.terminal = result.deadEnd = next.empty();
  }
  if (result.deadEnd) result.reward -= p.deadEndCost;
  return result;
}

double RapSimulator::reward(const PlanningState& state) {
  double total = 0;
  for (std::size_t t = 0; t < domain_->rewards.size(); ++t) {
    const RewardTree& tree = domain_->rewards[t];
    for (std::size_t l = 0; l < tree.leaves.size(); ++l) {
      bool matched = false;
      forEachMatch(state, rewardConditions_[t][l], [&](const Binding&) {
        matched = true;
        return false;
      });
      if (matched) {
        total += tree.weight * tree.leaves[l].reward;
        break;
      }
    }
  }
  return total;
}

// ---- Names ----------------------------------------------------------------------------------

std::string RapSimulator::decisionName(const Decision& decision) const {
  if (decision.isWait()) return "WAIT";
  std::string out = domain_->decisionRules[decision.rule].name;
  for (SymbolId id : decision.binding)
    if (id != kNoSymbol) out += " " + domain_->name(id);
  return out;
}

std::string RapSimulator::atomText(AtomId atom, const StateEntry* entry) const {
  std::string out = "(";
  const SymbolId* ids = atoms_.ids(atom);
  for (std::uint32_t i = 0; i < atoms_.arity(atom); ++i)
    out += (i ? " " : "") + domain_->name(ids[i]);
  out += ")";
  if (entry && entry->hasValue()) out += "=" + formatNumber(entry->value);
  return out;
}

std::string RapSimulator::stateText(const PlanningState& state) const {
  std::vector<std::string> facts;
  for (const StateEntry& e : state.entries) facts.push_back(atomText(e.atom, &e));
  std::sort(facts.begin(), facts.end());
  std::string out;
  for (const std::string& f : facts) out += (out.empty() ? "" : " ") + f;
  return out;
}

AtomId RapSimulator::atomOf(const std::vector<std::string>& symbols) {
  std::vector<SymbolId> ids;
  for (const std::string& s : symbols) ids.push_back(domain_->symbols->intern(s));
  return atoms_.intern(ids.data(), static_cast<std::uint32_t>(ids.size()));
}

}  // namespace relact::internal
