#include <doctest/doctest.h>
#include <yaml-cpp/yaml.h>

#include <random>
#include <set>

#include "relational/FactParser.h"
#include "relational/ForwardChainer.h"
#include "relational/RuleParser.h"

using namespace relact::internal;

namespace {

RuleSet rulesFromYaml(const std::string& yaml) {
  return parseRulesYaml(YAML::Load(yaml)["rules"], "test.yaml");
}

void add(RelationalState& state, const std::string& text) {
  state.apply(parseFact(text));
}

bool holds(const RelationalState& state, const std::string& text) {
  return state.contains(parseFact(text).symbols);
}

}  // namespace

TEST_CASE("rule variables bind across conditions and into effects") {
  RelationalState state;
  for (const char* f : {"(on a b)", "(on b c)", "(on c table)", "(clear a)"}) add(state, f);
  ForwardChainer chainer(rulesFromYaml(R"Y(
rules:
  - { name: above, vars: [X, Y], if: ["(on X Y)"], then: ["(above X Y)"] }
  - { name: top, vars: [X, Y], if: ["(on X Y)", "(clear X)"], then: ["(top X Y)"] })Y"));
  ChainResult result = chainer.run(state);
  CHECK(result.fixpoint);
  CHECK(result.error.empty());
  CHECK(result.firings == 4);
  CHECK(holds(state, "(above a b)"));
  CHECK(holds(state, "(above c table)"));
  CHECK(holds(state, "(top a b)"));
  CHECK(!holds(state, "(top b c)"));
  CHECK(state.size() == 8);
}

TEST_CASE("negation as failure: a negated condition holds while no such fact exists") {
  RelationalState state;
  for (const char* f : {"(block a)", "(block b)", "(busy b)"}) add(state, f);
  ForwardChainer chainer(rulesFromYaml(R"Y(
rules:
  - { name: free, vars: [X], if: ["(block X)", "(busy X)!"], then: ["(free X)"] }
  - { name: idle, vars: [Y], if: ["(block a)", "(busy Y)!"], then: ["(idle)"] })Y"));
  chainer.run(state);
  CHECK(holds(state, "(free a)"));
  CHECK(!holds(state, "(free b)"));
  CHECK(!holds(state, "(idle)"));  // Y only in a negated condition: "no busy fact at all"
  // Removing the fact a negated condition names activates the rule.
  state.remove({"busy", "b"});
  ChainResult result = chainer.run(state);
  CHECK(result.firings == 2);
  CHECK(holds(state, "(free b)"));
  CHECK(holds(state, "(idle)"));
}

TEST_CASE("effects add and remove facts, in the order written") {
  RelationalState state;
  add(state, "(KOMO)");
  add(state, "(conv KOMO)");
  ForwardChainer chainer(rulesFromYaml(R"Y(
rules:
  - name: run_after_plan
    if:   ["(conv KOMO)"]
    then: ["(KOMO)!", "(conv KOMO)!", "(runTrajectory)"])Y"));
  state.takeChanges();
  chainer.run(state);
  CHECK(!holds(state, "(KOMO)"));
  CHECK(!holds(state, "(conv KOMO)"));
  CHECK(holds(state, "(runTrajectory)"));
  std::vector<StateChange> changes = state.takeChanges();
  REQUIRE(changes.size() == 3);
  CHECK((changes[0].op == ChangeOp::Remove && toString(changes[0].fact) == "(KOMO)"));
  CHECK((changes[1].op == ChangeOp::Remove && toString(changes[1].fact) == "(conv KOMO)"));
  CHECK((changes[2].op == ChangeOp::Add && toString(changes[2].fact) == "(runTrajectory)"));
}

TEST_CASE("added effects carry their parameter block and value") {
  RelationalState state;
  add(state, "(target objA)");
  ForwardChainer chainer(rulesFromYaml(R"Y(
rules:
  - name: reach
    vars: [O]
    if: ["(target O)"]
    then: ['(Control pos endeff O){ tol=.01 PD=[1,1,1,10] mode="fast" hold=true }', "(go O)=2.5"])Y"));
  chainer.run(state);
  const Fact* control = state.find({"Control", "pos", "endeff", "objA"});
  REQUIRE(control);
  CHECK(control->params.number("tol") == 0.01);
  CHECK(control->params.array("PD") == std::vector<double>{1, 1, 1, 10});
  CHECK(control->params.string("mode") == std::string("fast"));
  CHECK(control->params.boolean("hold") == true);
  REQUIRE(state.find({"go", "objA"}));
  CHECK(state.find({"go", "objA"})->value == 2.5);
}

TEST_CASE("refraction: an instance fires once per activation, across run() calls") {
  RelationalState state;
  ForwardChainer chainer(rulesFromYaml(R"Y(
rules:
  - { name: echo, vars: [X], if: ["(ping X)"], then: ["(pong X)"] })Y"));
  add(state, "(ping 1)");
  CHECK(chainer.run(state).firings == 1);
  state.remove({"pong", "1"});
  CHECK(chainer.run(state).firings == 0);  // (ping 1) stayed true: no new activation
  CHECK(!holds(state, "(pong 1)"));
  add(state, "(ping 1){ louder=true }");  // new parameters are no new activation either
  CHECK(chainer.run(state).firings == 0);
  add(state, "(ping 2)");
  CHECK(chainer.run(state).firings == 1);  // only the new instance
  state.remove({"ping", "1"});
  CHECK(chainer.run(state).firings == 0);
  add(state, "(ping 1)");  // false, then true again: fires again
  CHECK(chainer.run(state).firings == 1);
  CHECK(holds(state, "(pong 1)"));
  // Removed and re-added between two runs also counts as false-then-true.
  state.remove({"ping", "2"});
  add(state, "(ping 2)");
  CHECK(chainer.run(state).firings == 1);
  CHECK(chainer.run(state).firings == 0);
}

TEST_CASE("max_fires bounds how often a rule fires over the whole run, until reset") {
  RelationalState state;
  ForwardChainer chainer(rulesFromYaml(R"Y(
rules:
  - name: replan
    vars: [A]
    if:   ["(moveerr A)", "(replannable A)"]
    then: ["(A)!", "(moveerr A)!", "(KOMO)"]
    max_fires: 3)Y"));
  add(state, "(replannable runTrajectory)");
  int replans = 0;
  for (int attempt = 0; attempt < 6; ++attempt) {  // the activity fails again and again
    add(state, "(runTrajectory)");
    add(state, "(moveerr runTrajectory)");
    replans += chainer.run(state).firings;
  }
  CHECK(replans == 3);
  CHECK(chainer.fireCounts() == std::vector<int>{3});
  CHECK(holds(state, "(moveerr runTrajectory)"));  // the fourth failure is left standing
  chainer.reset();
  CHECK(chainer.run(state).firings == 1);  // a new run: everything that holds fires afresh
  CHECK(!holds(state, "(moveerr runTrajectory)"));
}

TEST_CASE("an oscillating rule set is stopped within a few iterations, naming its rules") {
  RelationalState state;
  add(state, "(a)");
  add(state, "(unrelated)");
  ForwardChainer chainer(rulesFromYaml(R"Y(
rules:
  - { name: start, if: ["(unrelated)"], then: ["(started)"] }
  - { name: flip, if: ["(a)"], then: ["(a)!", "(b)"] }
  - { name: flop, if: ["(b)"], then: ["(b)!", "(a)"] })Y"));  // the default settings
  ChainResult result = chainer.run(state);
  CHECK(!result.fixpoint);
  CHECK(result.iterations <= 8);
  CHECK(result.error.find("no fixpoint") != std::string::npos);
  CHECK(result.error.find("recurs every 2 iterations") != std::string::npos);
  CHECK(result.error ==
        "ForwardChainer::run: no fixpoint: the rules loop, the same state recurs every 2 "
        "iterations (seen after 6); rules in the loop: flip flop");  // as docs/facts-and-rules.md
  CHECK(result.error.find("start") == std::string::npos);            // fired once, before the loop
  const Fact* error = state.find({"error", "rules"});
  REQUIRE(error);
  CHECK(error->params.string("msg") == result.error);
  // The kernel keeps running: the next run does not resume the oscillation by itself.
  ChainResult next = chainer.run(state);
  CHECK(next.fixpoint);
  CHECK(next.firings == 0);
}

TEST_CASE("a loop entered after a long derivation and with a long period is stopped too") {
  // A token walks a chain of 2000 nodes, then circles a ring of 37 nodes forever.
  RelationalState state;
  const int chain = 2000, ring = 37;
  for (int i = 0; i < chain; ++i)
    add(state, "(next c" + std::to_string(i) + " c" + std::to_string(i + 1) + ")");
  add(state, "(next c" + std::to_string(chain) + " r0)");
  for (int i = 0; i < ring; ++i)
    add(state, "(next r" + std::to_string(i) + " r" + std::to_string((i + 1) % ring) + ")");
  add(state, "(at c0)");
  ForwardChainer chainer(rulesFromYaml(R"Y(
rules:
  - { name: walk, vars: [X, Y], if: ["(at X)", "(next X Y)"], then: ["(at X)!", "(at Y)"] })Y"));
  ChainResult result = chainer.run(state);
  CHECK(!result.fixpoint);
  CHECK(result.iterations > chain);
  CHECK(result.iterations < 3 * (chain + ring));  // Brent: about 2 max(entry, period) + period
  CHECK(result.error.find("recurs every 37 iterations") != std::string::npos);
  CHECK(result.error.find("rules in the loop: walk") != std::string::npos);
}

TEST_CASE("a derivation of 10^5 sequential firings completes with the default settings") {
  // Each firing retracts the token and asserts it one node on: 10^5 iterations of one firing.
  RelationalState state;
  const int n = 100000;
  std::vector<SymbolId> ids{state.intern("next"), 0, 0};
  for (int i = 0; i < n; ++i) {
    ids[1] = state.intern("n" + std::to_string(i));
    ids[2] = state.intern("n" + std::to_string(i + 1));
    state.addTuple({ids.data(), 3}, {}, std::nullopt);
  }
  add(state, "(at n0)");
  ForwardChainer chainer(rulesFromYaml(R"Y(
rules:
  - { name: walk, vars: [X, Y], if: ["(at X)", "(next X Y)"], then: ["(at X)!", "(at Y)"] })Y"));
  ChainResult result = chainer.run(state);
  CHECK(result.fixpoint);
  CHECK(result.error.empty());
  CHECK(result.firings == n);
  CHECK(result.iterations == n + 1);  // the last one finds nothing to do
  CHECK(holds(state, "(at n100000)"));
  CHECK(!holds(state, "(at n0)"));
  CHECK(state.query({"at", "_"}).size() == 1);
}

TEST_CASE("kernel.max_chain_iterations > 0 still caps the iterations of one run") {
  RelationalState state;
  for (int i = 0; i < 100; ++i)
    add(state, "(next n" + std::to_string(i) + " n" + std::to_string(i + 1) + ")");
  add(state, "(at n0)");
  ForwardChainer chainer(rulesFromYaml(R"Y(
rules:
  - { name: walk, vars: [X, Y], if: ["(at X)", "(next X Y)"], then: ["(at X)!", "(at Y)"] })Y"),
                         50);
  ChainResult result = chainer.run(state);
  CHECK(!result.fixpoint);
  CHECK(result.iterations == 50);
  CHECK(result.firings == 50);
  CHECK(result.error.find("the cap of 50 iterations") != std::string::npos);
  CHECK(result.error.find("walk") != std::string::npos);
  CHECK(holds(state, "(at n50)"));
  REQUIRE(state.find({"error", "rules"}));
}

TEST_CASE("a loop bounded by max_fires is no loop: it ends by itself") {
  RelationalState state;
  add(state, "(a)");
  ForwardChainer chainer(rulesFromYaml(R"Y(
rules:
  - { name: flip, if: ["(a)"], then: ["(a)!", "(b)"], max_fires: 40 }
  - { name: flop, if: ["(b)"], then: ["(b)!", "(a)"] })Y"));
  ChainResult result = chainer.run(state);
  CHECK(result.fixpoint);
  CHECK(result.firings == 80);
  CHECK(holds(state, "(a)"));
}

TEST_CASE("a step re-checks each instance before it fires") {
  RelationalState state;
  add(state, "(x)");
  add(state, "(y)");
  ForwardChainer chainer(rulesFromYaml(R"Y(
rules:
  - { name: first, if: ["(x)"], then: ["(y)!", "(w)"] }
  - { name: second, if: ["(x)", "(y)"], then: ["(z)"] }
  - { name: third, if: ["(x)", "(w)!"], then: ["(v)"] })Y"));
  ChainResult result = chainer.run(state);
  CHECK(result.firings == 1);
  CHECK(holds(state, "(w)"));
  CHECK(!holds(state, "(z)"));  // (y) was removed by the first rule of the same step
  CHECK(!holds(state, "(v)"));  // (w) was added by it
}

TEST_CASE("a rule without positive conditions fires once, on the first run") {
  RelationalState state;
  ForwardChainer chainer(rulesFromYaml(R"Y(
rules:
  - { name: boot, if: [], then: ["(booted)"] }
  - { name: nobody, if: ["(someone)!"], then: ["(alone)"] })Y"));
  CHECK(chainer.run(state).firings == 2);
  CHECK(holds(state, "(booted)"));
  CHECK(holds(state, "(alone)"));
  CHECK(chainer.run(state).firings == 0);
}

TEST_CASE("transitive closure: semi-naive chaining derives each fact exactly once") {
  RelationalState state;
  const int n = 60;
  for (int i = 0; i < n; ++i)
    state.add(Fact{{"edge", "n" + std::to_string(i), "n" + std::to_string(i + 1)}, {}, {}, false});
  ForwardChainer chainer(rulesFromYaml(R"Y(
rules:
  - { name: base, vars: [X, Y], if: ["(edge X Y)"], then: ["(path X Y)"] }
  - { name: step, vars: [X, Y, Z], if: ["(path X Y)", "(edge Y Z)"], then: ["(path X Z)"] })Y"),
                         100000);
  ChainResult result = chainer.run(state);
  CHECK(result.fixpoint);
  CHECK(result.firings == n * (n + 1) / 2);
  CHECK(state.query({"path", "_", "_"}).size() == std::size_t(n * (n + 1) / 2));
  CHECK(holds(state, "(path n0 n60)"));
  CHECK(!holds(state, "(path n60 n0)"));
}

TEST_CASE("a multi-condition rule joins on bound arguments through the indexes") {
  // 3 conditions over 30000 facts: a loop over every combination would never finish.
  RelationalState state;
  std::mt19937 random(7);
  const int blocks = 10000;
  auto name = [](int i) { return "b" + std::to_string(i); };
  std::set<std::pair<int, int>> on;
  for (int i = 0; i < blocks; ++i) {
    int below = static_cast<int>(random() % blocks);
    on.insert({i, below});
    state.add(Fact{{"on", name(i), name(below)}, {}, {}, false});
    if (random() % 2) state.add(Fact{{"clear", name(i)}, {}, {}, false});
    if (random() % 3 == 0) state.add(Fact{{"heavy", name(i)}, {}, {}, false});
  }
  ForwardChainer chainer(rulesFromYaml(R"Y(
rules:
  - name: tower
    vars: [X, Y, Z]
    if: ["(on X Y)", "(on Y Z)", "(clear X)", "(heavy Z)!"]
    then: ["(tower X Y Z)"])Y"));
  ChainResult result = chainer.run(state);
  std::size_t expected = 0;
  for (auto [x, y] : on) {
    if (!state.contains({"clear", name(x)})) continue;
    for (auto it = on.lower_bound({y, -1}); it != on.end() && it->first == y; ++it)
      if (!state.contains({"heavy", name(it->second)})) {
        ++expected;
        CHECK(state.contains({"tower", name(x), name(y), name(it->second)}));
      }
  }
  CHECK(expected > 1000);
  CHECK(result.firings == static_cast<int>(expected));
  CHECK(state.query({"tower", "_", "_", "_"}).size() == expected);
}

TEST_CASE("a variable in the predicate position matches any predicate") {
  RelationalState state;
  add(state, "(moveerr runTrajectory)");
  add(state, "(runTrajectory)");
  ForwardChainer chainer(rulesFromYaml(R"Y(
rules:
  - { name: stop_failed, vars: [A, S], if: ["(S A)", "(failed S)"], then: ["(A)!"] })Y"));
  add(state, "(failed moveerr)");
  chainer.run(state);
  CHECK(!holds(state, "(runTrajectory)"));
}
