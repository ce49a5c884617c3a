#pragma once
// Simulates seeded episodes of a domain with a solver choosing every decision, and sums them up.
#include <cstdint>
#include <functional>
#include <string>

#include "planning/Solver.h"

namespace relact::internal {

struct EpisodeStatistics {
  int episodes = 0;
  double successRate = 0;
  double meanDuration = 0;
  double meanReturn = 0;
  double meanDecisions = 0;
  double msPerDecision = 0;
};

/// One decision of an episode, for --trace.
struct TraceStep {
  int episode;
  int decision;            // 1-based within the episode
  double time;             // simulated time before the decision
  std::string name;        // "activate_grasping handL objA", "WAIT"
  const StepResult* result;
};

using TraceFunction = std::function<void(const TraceStep&)>;

/// Episode e (0-based) samples the world from a stream seeded by (seed, e) and the solver from
/// another, so that the same seed gives the same episodes whatever else runs.
EpisodeStatistics runEpisodes(RapSimulator& simulator, const SolverOptions& options, int episodes,
                              std::uint64_t seed, const TraceFunction& trace = nullptr);

/// A one-line JSON summary: {"episodes":N,"success_rate":F,...}.
std::string toJson(const EpisodeStatistics& statistics);

}  // namespace relact::internal
