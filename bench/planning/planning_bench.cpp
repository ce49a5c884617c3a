// planning_bench [DOMAIN.g] [EPISODES] [BUDGET...]: the exact solver's optimum, state count and
// time; then, per budget (MCTS iterations = Monte Carlo rollouts per decision), MCTS and plain
// Monte Carlo alternating, each over the same seeded episodes.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "common/InputError.h"
#include "planning/DomainReader.h"
#include "planning/EpisodeRunner.h"
#include "planning/ExactSolver.h"

using namespace relact::internal;

namespace {

/// The first step's outcomes are deterministic in the domains this benchmark runs.
class NoChance : public Chance {
 public:
  std::uint32_t choose(const std::vector<double>&) override { return 0; }
  double duration(const DurationModel&, double mean) override { return mean; }
};

void printRow(const char* solver, int budget, const EpisodeStatistics& s, double optimum) {
  double gap = (optimum - s.meanReturn) / std::fabs(optimum) * 100;
  std::printf("| %s | %d | %.3f | %.2f | %.2f | %.2f %% | %.2f | %.2f |\n", solver, budget,
              s.successRate, s.meanDuration, s.meanReturn, gap, s.meanDecisions, s.msPerDecision);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  std::string file = argc > 1 ? argv[1] : RELACT_PLANNING_DOMAIN;
  int episodes = argc > 2 ? std::atoi(argv[2]) : 200;
  std::vector<int> budgets;
  for (int i = 3; i < argc; ++i) budgets.push_back(std::atoi(argv[i]));
  if (budgets.empty()) budgets = {100, 300, 1000};
  try {
    auto domain = std::make_shared<Domain>(loadDomain(file));
    RapSimulator sim(domain);
    NoChance none;
    PlanningState start = sim.initialState(none);
    auto t0 = std::chrono::steady_clock::now();
    ExactSolver exact(sim);
    double optimum = exact.value(start, 0);
    double exactMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::printf("domain: %s, %d episodes per row, seed 1\n", file.c_str(), episodes);
    // The simulator alone: random rollouts from the start, steps per second.
    Random random(9);
    long steps = 0;
    auto r0 = std::chrono::steady_clock::now();
    for (int i = 0; i < 20000; ++i) {
      RandomChance chance(random);
      PlanningState s = start;
      std::vector<Decision> ds, next;
      sim.decisions(s, ds);
      for (int taken = 0; !ds.empty(); ++taken, ++steps) {
        StepResult r = sim.step(s, ds[random.below(static_cast<std::uint32_t>(ds.size()))],
                                chance, taken, next);
        if (r.terminal) break;
        ds.swap(next);
      }
    }
    double rolloutSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count();
    std::printf("simulator: %ld random steps in %.2f s: %.2f M steps/s (%.2f us per step, with "
                "its decisions)\n",
                steps, rolloutSeconds, steps / rolloutSeconds * 1e-6, rolloutSeconds / steps * 1e6);
    std::printf("exact optimum %.4f: %zu (state, decisions taken) pairs in %.1f ms\n\n", optimum,
                exact.statesEvaluated(), exactMs);
    std::printf("| solver | budget | success | mean duration s | mean return | gap to optimum |"
                " decisions | ms/decision |\n|---|---|---|---|---|---|---|---|\n");
    SolverOptions options;
    options.kind = "exact";
    printRow("exact", 0, runEpisodes(sim, options, episodes, 1), optimum);
    for (int budget : budgets) {
      options.rollouts = budget;
      options.kind = "mcts";
      printRow("mcts", budget, runEpisodes(sim, options, episodes, 1), optimum);
      options.kind = "mc";
      printRow("mc", budget, runEpisodes(sim, options, episodes, 1), optimum);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "planning_bench: %s\n", e.what());
    return 2;
  }
  return 0;
}
