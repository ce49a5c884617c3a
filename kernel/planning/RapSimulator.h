#pragma once
// The RAP simulator (thesis §2.4.2): decisions from the decision rules plus WAIT; the WAIT
// operator lets the smallest time-to-go pass and turns each go-fact that ends into
// `(Terminate NAME args)`; after every step the world rules are chained to a fixpoint; a step
// pays stepCost, duration · timeCost and the reward trees; QUIT ends an episode with success,
// no decision or maxHorizon decisions end it as a dead end.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "planning/Domain.h"
#include "planning/PlanningState.h"
#include "planning/Random.h"

namespace relact::internal {

/// A ground decision: a decision rule and its binding, or WAIT (rule == kWait).
struct Decision {
  static constexpr std::uint32_t kWait = 0xffffffffu;
  std::uint32_t rule = kWait;
  std::vector<SymbolId> binding;
  bool isWait() const { return rule == kWait; }
};

bool operator==(const Decision& a, const Decision& b);

/// A sampled outcome of a stochastic rule: the rule (index among world rules, or among decision
/// rules when `decisionRule`), its binding and the effect block taken.
struct Observation {
  bool decisionRule = false;
  std::uint32_t rule = 0;
  std::uint32_t outcome = 0;
  std::vector<SymbolId> binding;
};

/// Where the random parts of a step come from: sampled (RandomChance) or enumerated (the exact
/// solver's scripted chance).
class Chance {
 public:
  virtual ~Chance() = default;
  virtual std::uint32_t choose(const std::vector<double>& probabilities) = 0;
  /// A time-to-go drawn for a go-fact whose expected remaining time is `mean`.
  virtual double duration(const DurationModel& model, double mean) = 0;
};

class RandomChance : public Chance {
 public:
  explicit RandomChance(Random& random) : random_(random) {}
  std::uint32_t choose(const std::vector<double>& probabilities) override;
  double duration(const DurationModel& model, double mean) override;

 private:
  Random& random_;
};

struct StepResult {
  double reward = 0;
  double duration = 0;
  bool terminal = false;
  bool success = false;
  bool deadEnd = false;
  std::vector<Observation> observations;
  /// The go-facts that ended in this step (WAIT), as atoms.
  std::vector<AtomId> terminated;
};

class RapSimulator {
 public:
  /// Variables of one rule, at most (the reader enforces it).
  static constexpr std::uint32_t kMaxVariables = 32;
  explicit RapSimulator(std::shared_ptr<const Domain> domain);

  const Domain& domain() const { return *domain_; }
  /// START_STATE chained to a fixpoint.
  PlanningState initialState(Chance& chance);
  /// The decisions in `state`, in rule order (WAIT last, when something runs and hasWait).
  void decisions(const PlanningState& state, std::vector<Decision>& out);
  /// Applies `decision` (taken as the `decisionsBefore`+1-th of the episode) and chains.
  /// `next` receives the decisions of the new state (empty when terminal).
  StepResult step(PlanningState& state, const Decision& decision, Chance& chance,
                  int decisionsBefore, std::vector<Decision>& next);
  /// The reward trees on `state`.
  double reward(const PlanningState& state);

  /// Outcome probabilities used when sampling world rule `rule` (the domain's p by default).
  void setOutcomeProbabilities(std::uint32_t rule, std::vector<double> probabilities);
  const std::vector<double>& outcomeProbabilities(std::uint32_t rule) const {
    return worldProbabilities_[rule];
  }

  // ---- Names, for traces, facts and tests -----------------------------------------------------
  std::string decisionName(const Decision& decision) const;
  std::string atomText(AtomId atom, const StateEntry* entry = nullptr) const;
  std::string stateText(const PlanningState& state) const;
  /// The atom of a fact given as symbols (interning it).
  AtomId atomOf(const std::vector<std::string>& symbols);
  AtomTable& atoms() { return atoms_; }
  const AtomTable& atoms() const { return atoms_; }
  /// Chains the world rules on `state` (after an outside change, e.g. the Planner's).
  void chain(PlanningState& state, Chance& chance, std::vector<Observation>* observations);

 private:
  struct CompiledConditions {
    std::vector<const Literal*> positive;
    std::vector<const Literal*> negative;
    std::uint32_t variables = 0;
    std::vector<bool> existential;  // only in negated conditions
  };
  using Binding = std::vector<SymbolId>;
  /// The variables one unification bound, to undo it; no heap (a rule has <= kMaxVariables).
  struct BoundList {
    std::uint32_t size = 0;
    std::uint32_t items[kMaxVariables];
    void push(std::uint32_t v) { items[size++] = v; }
  };

  CompiledConditions compile(const std::vector<Literal>& conditions, std::size_t variables) const;
  template <class Visit>
  void forEachMatch(const PlanningState& state, const CompiledConditions& c, Visit&& visit);
  template <class Visit>
  bool matchFrom(const PlanningState& state, const CompiledConditions& c, std::size_t depth,
                 Binding& binding, Visit& visit);
  bool unify(const Literal& literal, AtomId atom, Binding& binding,
             const std::vector<bool>* injectiveOver, BoundList& newlyBound) const;
  bool negativesHold(const PlanningState& state, const CompiledConditions& c, Binding& binding);
  bool holds(const PlanningState& state, const CompiledConditions& c, Binding& binding);
  bool valueMatches(const Literal& literal, const StateEntry& entry) const;
  AtomId ground(const Literal& literal, const Binding& binding);
  bool apply(PlanningState& state, const std::vector<Literal>& block, const Binding& binding);
  bool wouldChange(const PlanningState& state, const std::vector<Literal>& block,
                   const Binding& binding);
  void wait(PlanningState& state, Chance& chance, StepResult& result);

  std::shared_ptr<const Domain> domain_;
  AtomTable atoms_;
  std::vector<CompiledConditions> worldConditions_, decisionConditions_;
  std::vector<std::vector<CompiledConditions>> rewardConditions_;
  std::vector<std::vector<double>> worldProbabilities_;
  std::vector<SymbolId> scratchIds_;
  std::vector<SymbolId> matches_;  // bindings found in a chaining round, flat
};

}  // namespace relact::internal
