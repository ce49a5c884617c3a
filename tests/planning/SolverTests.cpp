// The solvers: MCTS finds the optimal first decision where the greedy one is wrong and matches the
// exact value; the same seed gives the same episodes.
#include <cmath>
#include <stdexcept>

#include "PlanningTestSupport.h"
#include "planning/EpisodeRunner.h"
#include "planning/ExactSolver.h"
#include "planning/MctsSolver.h"
#include "relational/Fact.h"

using namespace relact::internal;
using namespace relact::internal::testing;

namespace {

/// The expected reward of a decision and the WAIT after it: what a greedy planner compares.
double greedyValue(RapSimulator& sim, const PlanningState& start, const std::string& name) {
  const std::vector<double>& p = {0.8, 0.2};
  double value = 0;
  for (std::uint32_t outcome = 0; outcome < 2; ++outcome) {
    ScriptedOutcomes chance({outcome});
    PlanningState s = start;
    std::vector<Decision> ds, next;
    sim.decisions(s, ds);
    StepResult decide = sim.step(s, byName(sim, ds, name), chance, 0, next);
    StepResult wait = sim.step(s, byName(sim, next, "WAIT"), chance, 1, next);
    // slowFit samples nothing: its one outcome counts once.
    bool sampled = !wait.observations.empty();
    value += (sampled ? p[outcome] : 0.5) * (decide.reward + wait.reward);
  }
  return value;
}

}  // namespace

TEST_SUITE("planning.solvers") {
  TEST_CASE("MCTS takes the slow fit in the trap domain, where the greedy choice is the fast fit") {
    auto domain = domainFile("trap.g");
    RapSimulator sim(domain);
    ScriptedOutcomes none({});
    PlanningState start = sim.initialState(none);
    std::vector<Decision> ds;
    sim.decisions(start, ds);
    REQUIRE(names(sim, ds) == std::vector<std::string>{"fastFit p1", "slowFit p1"});

    // Greedy, over the decision and its WAIT: fast 0.8 (10 - 1.2) + 0.2 (-1.2) = 6.8 beats
    // slow 10 - 3.7 = 6.3.
    CHECK(greedyValue(sim, start, "fastFit p1") == doctest::Approx(6.8));
    CHECK(greedyValue(sim, start, "slowFit p1") == doctest::Approx(6.3));

    ExactSolver exact(sim);
    std::vector<double> q = exact.decisionValues(start, 0, ds);
    CHECK(q[1] == doctest::Approx(6.3));
    CHECK(q[0] < q[1] - 2);  // a broken part costs a 20 s repair

    SolverOptions options;
    options.rollouts = 3000;
    options.seed = 11;
    MctsSolver mcts(sim, options);
    std::size_t pick = mcts.choose(start, 0, ds);
    CHECK(sim.decisionName(ds[pick]) == "slowFit p1");
    // Tolerance: the slow fit's outcome is deterministic, so its mean return is exact.
    CHECK(mcts.rootValues()[1] == doctest::Approx(q[1]).epsilon(0.01));
    // The fast fit's mean includes exploration below the optimum: below the slow fit, and not far
    // below its own exact value.
    CHECK(mcts.rootValues()[0] < mcts.rootValues()[1]);
  }

  TEST_CASE("MCTS matches the exact value of the two-action domain within 3 %") {
    auto domain = domainFile("two_actions.g");
    RapSimulator sim(domain);
    ScriptedOutcomes none({});
    PlanningState start = sim.initialState(none);
    std::vector<Decision> ds;
    sim.decisions(start, ds);
    ExactSolver exact(sim);
    double optimum = exact.value(start, 0);
    SolverOptions options;
    options.rollouts = 4000;
    MctsSolver mcts(sim, options);
    std::size_t pick = mcts.choose(start, 0, ds);
    CHECK(sim.decisionName(ds[pick]) == "quickGrasp handL objA");
    CHECK(mcts.rootValues()[pick] == doctest::Approx(optimum).epsilon(0.03));
  }

  TEST_CASE("over seeded episodes MCTS comes within 5 % of the exact optimum of the assembly") {
    auto domain = domainFile("assembly.g");
    RapSimulator sim(domain);
    ScriptedOutcomes none({});
    PlanningState start = sim.initialState(none);
    ExactSolver exact(sim);
    double optimum = exact.value(start, 0);
    CHECK(optimum > 50);
    SolverOptions options;
    options.rollouts = 250;
    EpisodeStatistics mcts = runEpisodes(sim, options, 24, 5);
    CHECK(mcts.successRate == 1);
    // 24 episodes: the sampling error of the mean return is about 2 here.
    CHECK(mcts.meanReturn > optimum * 0.95 - 2);
  }

  TEST_CASE("the same seed gives the same episodes, for every solver") {
    auto domain = domainFile("assembly.g");
    RapSimulator sim(domain);
    for (const char* kind : {"mcts", "mc", "exact"}) {
      CAPTURE(kind);
      SolverOptions options;
      options.kind = kind;
      options.rollouts = 60;
      std::vector<std::string> traceA, traceB;
      auto record = [](std::vector<std::string>& into) {
        return [&into](const TraceStep& s) {
          into.push_back(std::to_string(s.episode) + " " + formatNumber(s.time) + " " + s.name);
        };
      };
      EpisodeStatistics a = runEpisodes(sim, options, 5, 42, record(traceA));
      EpisodeStatistics b = runEpisodes(sim, options, 5, 42, record(traceB));
      CHECK(traceA == traceB);
      CHECK(a.meanReturn == b.meanReturn);
      CHECK(a.meanDuration == b.meanDuration);
      CHECK(!traceA.empty());
    }
  }

  TEST_CASE("an unknown solver is refused") {
    auto domain = domainFile("trap.g");
    RapSimulator sim(domain);
    SolverOptions options;
    options.kind = "greedy";
    CHECK_THROWS_AS(makeSolver(sim, options), std::invalid_argument);
  }
}
