// The RAP simulator against examples worked by hand (configs/planning/two_actions.g): the WAIT
// times, the sampled outcomes, the rewards and the discounted returns.
#include <cmath>
#include <stdexcept>

#include "PlanningTestSupport.h"
#include "planning/ExactSolver.h"
#include "relational/Fact.h"

using namespace relact::internal;
using namespace relact::internal::testing;

TEST_SUITE("planning.simulator") {
  TEST_CASE("the slow grasp: one decision, one WAIT of 4 s, return -0.1 + (10 - 0.1 - 4) = 5.8") {
    auto domain = domainFile("two_actions.g");
    RapSimulator sim(domain);
    ScriptedOutcomes chance({});
    PlanningState s = sim.initialState(chance);
    std::vector<Decision> ds, next;
    sim.decisions(s, ds);
    // Nothing runs yet, so WAIT is not offered.
    CHECK(names(sim, ds) == std::vector<std::string>{"quickGrasp handL objA", "slowGrasp handL objA"});

    StepResult r1 = sim.step(s, byName(sim, ds, "slowGrasp handL objA"), chance, 0, next);
    CHECK(r1.duration == 0);
    CHECK(r1.reward == doctest::Approx(-0.1));  // stepCost only
    CHECK_FALSE(r1.terminal);
    CHECK(names(sim, next) == std::vector<std::string>{"WAIT"});
    CHECK(sim.stateText(s) == "(busy handL) (hand handL) (obj objA) (slow handL objA)=4");

    StepResult r2 = sim.step(s, next[0], chance, 1, next);
    CHECK(r2.duration == 4);
    REQUIRE(r2.terminated.size() == 1);
    CHECK(sim.atomText(r2.terminated[0]) == "(slow handL objA)");
    CHECK(r2.reward == doctest::Approx(10 - 0.1 - 4 * 1));  // REWARD leaf, stepCost, timeCost
    CHECK(r2.success);
    CHECK(r2.terminal);
    // The termination rule turned (Terminate slow handL objA) into its effects.
    CHECK(sim.stateText(s) == "(QUIT) (grasped objA) (hand handL) (obj objA)");
    double ret = r1.reward + std::pow(0.9, r1.duration) * r2.reward;
    CHECK(ret == doctest::Approx(5.8));
  }

  TEST_CASE("the quick grasp slips once, then holds: t = 3 s, return -1.7 + 0.9^1.5 * 8.3") {
    auto domain = domainFile("two_actions.g");
    RapSimulator sim(domain);
    ScriptedOutcomes chance({1, 0});  // the slip block, then the success block
    PlanningState s = sim.initialState(chance);
    std::vector<Decision> ds, next;
    sim.decisions(s, ds);
    double time = 0, discount = 1, ret = 0;
    int taken = 0;
    auto take = [&](const std::string& name) {
      StepResult r = sim.step(s, byName(sim, ds, name), chance, taken++, next);
      ret += discount * r.reward;
      discount *= std::pow(0.9, r.duration);
      time += r.duration;
      ds = next;
      return r;
    };
    take("quickGrasp handL objA");
    StepResult slip = take("WAIT");
    CHECK(slip.duration == 1.5);
    CHECK(slip.reward == doctest::Approx(-0.1 - 1.5));
    REQUIRE(slip.observations.size() == 1);
    CHECK(slip.observations[0].outcome == 1);
    CHECK_FALSE(slip.terminal);
    CHECK(sim.stateText(s) == "(hand handL) (obj objA)");  // back to the start
    take("quickGrasp handL objA");
    StepResult hold = take("WAIT");
    CHECK(hold.success);
    CHECK(time == 3);
    CHECK(ret == doctest::Approx(-0.1 - 1.6 + std::pow(0.9, 1.5) * (-0.1 + 8.4)));
    CHECK(chance.allUsed());
  }

  TEST_CASE("the exact value is V = 6.3 / (1 - 0.2 * 0.9^1.5): the quick grasp, retried") {
    // V = -0.1 + 0.8 (10 - 1.6) + 0.2 (-1.6 + 0.9^1.5 V); the slow grasp gives only 5.8.
    auto domain = domainFile("two_actions.g");
    RapSimulator sim(domain);
    ExactSolver exact(sim);
    ScriptedOutcomes chance({});
    PlanningState s = sim.initialState(chance);
    double expected = 6.3 / (1 - 0.2 * std::pow(0.9, 1.5));
    CHECK(exact.value(s, 0) == doctest::Approx(expected).epsilon(1e-6));
    std::vector<Decision> ds;
    sim.decisions(s, ds);
    std::vector<double> q = exact.decisionValues(s, 0, ds);
    CHECK(q[1] == doctest::Approx(5.8));
    CHECK(sim.decisionName(ds[exact.choose(s, 0, ds)]) == "quickGrasp handL objA");
  }

  TEST_CASE("WAIT ends every action with the smallest time-to-go and lowers the others") {
    auto domain = std::make_shared<Domain>(parseDomain(
        "a b c go\n"
        "START_STATE { (a)=2 (b)=5; (c)=2 }\n"
        "Rule { X, { (Terminate X) } { (Terminate X)! (go X) } }\n",
        "wait.g"));
    RapSimulator sim(domain);
    ScriptedOutcomes chance({});
    PlanningState s = sim.initialState(chance);
    std::vector<Decision> ds, next;
    sim.decisions(s, ds);
    REQUIRE(names(sim, ds) == std::vector<std::string>{"WAIT"});
    StepResult r = sim.step(s, ds[0], chance, 0, next);
    CHECK(r.duration == 2);
    CHECK(r.terminated.size() == 2);
    CHECK(sim.stateText(s) == "(b)=3 (go a) (go c)");
    r = sim.step(s, next[0], chance, 1, next);
    CHECK(r.duration == 3);
    CHECK(sim.stateText(s) == "(go a) (go b) (go c)");
    // Nothing runs and no decision rule applies: a dead end that costs deadEndCost.
    CHECK(r.deadEnd);
    CHECK(r.reward == doctest::Approx(-0.1 - 3 - 100));
  }

  TEST_CASE("stochastic durations: normal truncated at 0 and uniform on [min, max]") {
    auto domain = std::make_shared<Domain>(parseDomain(
        "a b\nSTART_STATE { (a){ min=4 max=6 }=5 (b){ sd=1 }=20 }\n", "durations.g"));
    RapSimulator sim(domain);
    Random random(3);
    RandomChance chance(random);
    double sum = 0;
    for (int i = 0; i < 400; ++i) {
      PlanningState s = sim.initialState(chance);
      std::vector<Decision> ds, next;
      sim.decisions(s, ds);
      StepResult r = sim.step(s, ds[0], chance, 0, next);
      CHECK(r.duration >= 4);
      CHECK(r.duration <= 6);
      REQUIRE(r.terminated.size() == 1);
      sum += r.duration;
      // The other action's expected time-to-go dropped by the time that passed.
      CHECK(sim.stateText(s).find("(b)=" + formatNumber(snapTime(20 - r.duration))) !=
            std::string::npos);
    }
    CHECK(sum / 400 == doctest::Approx(5).epsilon(0.03));
    CHECK_THROWS_AS(ExactSolver{sim}, std::invalid_argument);
  }

  TEST_CASE("bindings are injective: two variables never take the same constant") {
    auto domain = std::make_shared<Domain>(parseDomain(
        "obj pair a b\nSTART_STATE { (obj a) (obj b) }\n"
        "Rule { X, Y, { (obj X) (obj Y) } { (pair X Y) } }\n",
        "injective.g"));
    RapSimulator sim(domain);
    ScriptedOutcomes chance({});
    PlanningState s = sim.initialState(chance);
    CHECK(sim.stateText(s) == "(obj a) (obj b) (pair a b) (pair b a)");
  }

  TEST_CASE("a rule set that never settles is an error, not a hang") {
    auto domain = std::make_shared<Domain>(parseDomain(
        "on\nSTART_STATE { }\nRule { { (on)! } { (on) } }\nRule { { (on) } { (on)! } }\n",
        "flip.g"));
    RapSimulator sim(domain);
    ScriptedOutcomes chance({});
    CHECK_THROWS_WITH_AS(sim.initialState(chance),
                         doctest::Contains("no fixpoint"), std::runtime_error);
  }
}
