#pragma once
// A planner that picks one decision of a RAP state: MCTS (UCT with chance nodes), plain Monte
// Carlo (random rollouts per decision, the original's baseline) or the exact solver.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "planning/RapSimulator.h"

namespace relact::internal {

struct SolverOptions {
  /// "mcts", "mc" or "exact".
  std::string kind = "mcts";
  /// Deterministic budget per decision: MCTS iterations or Monte Carlo rollouts.
  int rollouts = 1000;
  /// Wall-clock budget per decision in ms; > 0 replaces `rollouts` (not reproducible).
  double budgetMs = 0;
  /// UCT exploration constant, relative to the spread of the returns seen.
  double exploration = 1.0;
  std::uint64_t seed = 1;
};

class Solver {
 public:
  virtual ~Solver() = default;
  /// The index into `decisions` (non-empty) to take in `state`, the `decisionsTaken`+1-th
  /// decision of the episode.
  virtual std::size_t choose(const PlanningState& state, int decisionsTaken,
                             const std::vector<Decision>& decisions) = 0;
  /// Restarts the solver's random stream (a new episode).
  virtual void reseed(std::uint64_t seed) = 0;
};

/// std::invalid_argument for an unknown kind; the exact solver refuses (std::invalid_argument)
/// a domain with stochastic durations.
std::unique_ptr<Solver> makeSolver(RapSimulator& simulator, const SolverOptions& options);

/// Budget bookkeeping shared by the sampling solvers.
class SolverBudget {
 public:
  explicit SolverBudget(const SolverOptions& options);
  /// True while another iteration may start (`done` iterations so far).
  bool more(int done) const;

 private:
  int rollouts_;
  double budgetMs_;
  std::int64_t start_;
};

/// A random rollout from `state` until the episode ends; its discounted return.
double randomRollout(RapSimulator& simulator, PlanningState state, int decisionsTaken,
                     std::vector<Decision> decisions, Random& random);

}  // namespace relact::internal
