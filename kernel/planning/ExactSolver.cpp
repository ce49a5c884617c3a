#include "planning/ExactSolver.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace relact::internal {

namespace {

/// Follows a script of outcome indices and extends it with 0s; records how many outcomes each
/// choice had, so that the caller can step through every path like an odometer.
class ScriptedChance : public Chance {
 public:
  std::vector<std::uint32_t> script;
  std::vector<std::uint32_t> options;
  double probability = 1;

  void restart() {
    position_ = 0;
    probability = 1;
    options.resize(script.size());
  }
  std::uint32_t choose(const std::vector<double>& p) override {
    if (position_ == script.size()) {
      script.push_back(0);
      options.push_back(0);
    }
    std::uint32_t k = script[position_];
    options[position_] = static_cast<std::uint32_t>(p.size());
    probability *= p[k];
    ++position_;
    return k;
  }
  double duration(const DurationModel& model, double mean) override {
    if (model.kind != DurationModel::Kind::Fixed)
      throw std::logic_error("ScriptedChance: stochastic duration");
    return mean;
  }
  /// The next path; false when all were visited.
  bool advance() {
    script.resize(position_);
    while (!script.empty()) {
      if (script.back() + 1 < options[script.size() - 1]) {
        script.back()++;
        return true;
      }
      script.pop_back();
    }
    return false;
  }

 private:
  std::size_t position_ = 0;
};

}  // namespace

ExactSolver::ExactSolver(RapSimulator& simulator, std::size_t maxStates)
    : simulator_(simulator), maxStates_(maxStates) {
  if (simulator.domain().hasStochasticDurations())
    throw std::invalid_argument(
        "exact solver: domain " + simulator.domain().file +
        " has stochastic durations (sd, min, max), which cannot be enumerated; use mcts or mc");
}

double ExactSolver::decisionValue(const PlanningState& state, int depth,
                                  const Decision& decision) {
  const double gamma = simulator_.domain().parameters.gamma;
  ScriptedChance chance;
  std::vector<Decision> next;
  double expected = 0;
  do {
    chance.restart();
    PlanningState s = state;
    StepResult r = simulator_.step(s, decision, chance, depth, next);
    if (chance.probability <= 0) continue;
    double g = r.reward;
    if (!r.terminal) g += std::pow(gamma, r.duration) * value(s, depth + 1, next);
    expected += chance.probability * g;
  } while (chance.advance());
  return expected;
}

double ExactSolver::value(const PlanningState& state, int depth,
                          const std::vector<Decision>& decisions) {
  Key key{state, depth};
  if (auto it = memo_.find(key); it != memo_.end()) return it->second;
  if (memo_.size() >= maxStates_)
    throw std::runtime_error("exact solver: more than " + std::to_string(maxStates_) +
                             " states; the domain is too large for it (use mcts)");
  double best = -std::numeric_limits<double>::infinity();
  for (const Decision& d : decisions) best = std::max(best, decisionValue(state, depth, d));
  memo_.emplace(std::move(key), best);
  return best;
}

double ExactSolver::value(const PlanningState& state, int decisionsTaken) {
  std::vector<Decision> decisions;
  simulator_.decisions(state, decisions);
  if (decisions.empty()) return -simulator_.domain().parameters.deadEndCost;
  return value(state, decisionsTaken, decisions);
}

std::vector<double> ExactSolver::decisionValues(const PlanningState& state, int decisionsTaken,
                                                const std::vector<Decision>& decisions) {
  std::vector<double> values;
  for (const Decision& d : decisions) values.push_back(decisionValue(state, decisionsTaken, d));
  return values;
}

std::size_t ExactSolver::choose(const PlanningState& state, int decisionsTaken,
                                const std::vector<Decision>& decisions) {
  std::vector<double> values = decisionValues(state, decisionsTaken, decisions);
  std::size_t best = 0;
  for (std::size_t i = 1; i < values.size(); ++i)
    if (values[i] > values[best] + 1e-12) best = i;
  return best;
}

}  // namespace relact::internal
