#include "planning/Solver.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "planning/ExactSolver.h"
#include "planning/MctsSolver.h"
#include "planning/MonteCarloSolver.h"

namespace relact::internal {

namespace {

std::int64_t nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace

std::unique_ptr<Solver> makeSolver(RapSimulator& simulator, const SolverOptions& options) {
  if (options.kind == "mcts") return std::make_unique<MctsSolver>(simulator, options);
  if (options.kind == "mc") return std::make_unique<MonteCarloSolver>(simulator, options);
  if (options.kind == "exact") return std::make_unique<ExactSolver>(simulator);
  throw std::invalid_argument("unknown solver '" + options.kind + "' (known: mcts, mc, exact)");
}

SolverBudget::SolverBudget(const SolverOptions& options)
    : rollouts_(options.rollouts), budgetMs_(options.budgetMs), start_(nowNs()) {}

bool SolverBudget::more(int done) const {
  if (budgetMs_ > 0) return done == 0 || (nowNs() - start_) * 1e-6 < budgetMs_;
  return done < rollouts_;
}

double randomRollout(RapSimulator& simulator, PlanningState state, int decisionsTaken,
                     std::vector<Decision> decisions, Random& random) {
  RandomChance chance(random);
  double total = 0, discount = 1;
  const double gamma = simulator.domain().parameters.gamma;
  std::vector<Decision> next;
  for (int taken = decisionsTaken; !decisions.empty(); ++taken) {
    const Decision& d = decisions[random.below(static_cast<std::uint32_t>(decisions.size()))];
    StepResult r = simulator.step(state, d, chance, taken, next);
    total += discount * r.reward;
    if (r.terminal) break;
    discount *= std::pow(gamma, r.duration);
    decisions.swap(next);
  }
  return total;
}

}  // namespace relact::internal
