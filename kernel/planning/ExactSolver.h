#pragma once
// The exact solver for small domains: memoised expectimax over the reachable states, with every
// stochastic outcome enumerated with its probability. The value is exact for the episode the
// simulator defines (finite horizon maxHorizon), so it tells how far the sampling solvers are
// from optimal. Stochastic durations cannot be enumerated: such a domain is refused.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "planning/Solver.h"

namespace relact::internal {

class ExactSolver : public Solver {
 public:
  /// std::invalid_argument if the domain has stochastic durations.
  explicit ExactSolver(RapSimulator& simulator, std::size_t maxStates = 2000000);
  std::size_t choose(const PlanningState& state, int decisionsTaken,
                     const std::vector<Decision>& decisions) override;
  void reseed(std::uint64_t) override {}

  /// The optimal expected return from `state` before its `decisionsTaken`+1-th decision.
  double value(const PlanningState& state, int decisionsTaken);
  /// The optimal expected return of each decision.
  std::vector<double> decisionValues(const PlanningState& state, int decisionsTaken,
                                     const std::vector<Decision>& decisions);
  /// Distinct (state, decisions taken) pairs evaluated so far.
  std::size_t statesEvaluated() const { return memo_.size(); }

 private:
  struct Key {
    PlanningState state;
    int depth;
    bool operator==(const Key& o) const { return depth == o.depth && state == o.state; }
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const { return k.state.hash() * 31 + k.depth; }
  };

  double value(const PlanningState& state, int depth, const std::vector<Decision>& decisions);
  double decisionValue(const PlanningState& state, int depth, const Decision& decision);

  RapSimulator& simulator_;
  std::size_t maxStates_;
  std::unordered_map<Key, double, KeyHash> memo_;
};

}  // namespace relact::internal
