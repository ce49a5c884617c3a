#pragma once
// Plain Monte Carlo, the original's baseline: the budget's random rollouts are spread evenly over
// the decisions; the one with the best mean return is taken.
#include "planning/Solver.h"

namespace relact::internal {

class MonteCarloSolver : public Solver {
 public:
  MonteCarloSolver(RapSimulator& simulator, const SolverOptions& options);
  std::size_t choose(const PlanningState& state, int decisionsTaken,
                     const std::vector<Decision>& decisions) override;
  void reseed(std::uint64_t seed) override { random_.reseed(seed); }

 private:
  RapSimulator& simulator_;
  SolverOptions options_;
  Random random_;
};

}  // namespace relact::internal
