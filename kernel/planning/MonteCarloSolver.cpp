#include "planning/MonteCarloSolver.h"

#include <cmath>
#include <limits>

namespace relact::internal {

MonteCarloSolver::MonteCarloSolver(RapSimulator& simulator, const SolverOptions& options)
    : simulator_(simulator), options_(options), random_(options.seed) {}

std::size_t MonteCarloSolver::choose(const PlanningState& state, int decisionsTaken,
                                     const std::vector<Decision>& decisions) {
  std::vector<double> total(decisions.size(), 0);
  std::vector<int> count(decisions.size(), 0);
  SolverBudget budget(options_);
  RandomChance chance(random_);
  const double gamma = simulator_.domain().parameters.gamma;
  std::vector<Decision> next;
  for (int i = 0; budget.more(i); ++i) {
    std::size_t a = static_cast<std::size_t>(i) % decisions.size();
    PlanningState s = state;
    StepResult r = simulator_.step(s, decisions[a], chance, decisionsTaken, next);
    double g = r.reward;
    if (!r.terminal)
      g += std::pow(gamma, r.duration) *
           randomRollout(simulator_, std::move(s), decisionsTaken + 1, next, random_);
    total[a] += g;
    count[a]++;
  }
  std::size_t best = 0;
  double bestMean = -std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < decisions.size(); ++a) {
    double mean = count[a] ? total[a] / count[a] : -std::numeric_limits<double>::infinity();
    if (mean > bestMean) {
      bestMean = mean;
      best = a;
    }
  }
  return best;
}

}  // namespace relact::internal
