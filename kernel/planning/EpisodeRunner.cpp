#include "planning/EpisodeRunner.h"

#include <chrono>
#include <cmath>
#include <cstdio>

namespace relact::internal {

namespace {

std::uint64_t streamSeed(std::uint64_t seed, int episode, int stream) {
  std::uint64_t z = seed * 0x9e3779b97f4a7c15ull + static_cast<std::uint64_t>(episode) * 2 +
                    static_cast<std::uint64_t>(stream);
  z = (z ^ (z >> 33)) * 0xff51afd7ed558ccdull;
  return z ^ (z >> 33);
}

std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", std::isfinite(x) ? x : 0.0);
  return buffer;
}

}  // namespace

EpisodeStatistics runEpisodes(RapSimulator& simulator, const SolverOptions& options, int episodes,
                              std::uint64_t seed, const TraceFunction& trace) {
  std::unique_ptr<Solver> solver = makeSolver(simulator, options);
  const WorldParameters& p = simulator.domain().parameters;
  EpisodeStatistics stats;
  stats.episodes = episodes;
  double solverSeconds = 0;
  long decisionsTotal = 0;
  for (int e = 0; e < episodes; ++e) {
    Random world(streamSeed(seed, e, 0));
    RandomChance chance(world);
    solver->reseed(streamSeed(seed, e, 1));
    PlanningState state = simulator.initialState(chance);
    std::vector<Decision> decisions, next;
    simulator.decisions(state, decisions);
    double time = 0, total = 0, discount = 1;
    bool success = false;
    int taken = 0;
    if (decisions.empty()) total = -p.deadEndCost;
    while (!decisions.empty()) {
      auto start = std::chrono::steady_clock::now();
      std::size_t pick = solver->choose(state, taken, decisions);
      solverSeconds +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      Decision decision = decisions[pick];
      StepResult r = simulator.step(state, decision, chance, taken, next);
      ++taken;
      if (trace) trace({e, taken, time, simulator.decisionName(decision), &r});
      total += discount * r.reward;
      discount *= std::pow(p.gamma, r.duration);
      time += r.duration;
      if (r.terminal) {
        success = r.success;
        break;
      }
      decisions.swap(next);
    }
    decisionsTotal += taken;
    stats.successRate += success;
    stats.meanDuration += time;
    stats.meanReturn += total;
    stats.meanDecisions += taken;
  }
  if (episodes > 0) {
    stats.successRate /= episodes;
    stats.meanDuration /= episodes;
    stats.meanReturn /= episodes;
    stats.meanDecisions /= episodes;
  }
  stats.msPerDecision = decisionsTotal ? solverSeconds * 1e3 / decisionsTotal : 0;
  return stats;
}

std::string toJson(const EpisodeStatistics& s) {
  return "{\"episodes\":" + std::to_string(s.episodes) +
         ",\"success_rate\":" + number(s.successRate) +
         ",\"mean_duration\":" + number(s.meanDuration) +
         ",\"mean_return\":" + number(s.meanReturn) +
         ",\"mean_decisions\":" + number(s.meanDecisions) +
         ",\"ms_per_decision\":" + number(s.msPerDecision) + "}";
}

}  // namespace relact::internal
