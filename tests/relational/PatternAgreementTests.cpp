// One table of (pattern, fact, expected) run through every place that matches a fact pattern:
// the state's query and isTrue, the scenario's goal and fail in a kernel run, the shell's
// timeline filter and the share section's filter. They must agree row by row.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "cli/ShellTimelineFilter.h"
#include "core/Kernel.h"
#include "core/SharedState.h"
#include "relational/FactParser.h"
#include "relational/FactPattern.h"
#include "share/FactFilter.h"

using namespace relact::internal;

namespace {

struct Row {
  const char* pattern;
  const char* fact;
  bool expected;
};

const Row kRows[] = {
    {"(on ?X ?X)", "(on a b)", false},  // a repeated variable is one symbol, everywhere
    {"(on ?X ?X)", "(on a a)", true},
    {"(on ?X ?Y)", "(on a b)", true},
    {"(on ?X ?Y)", "(on a a)", true},
    {"(on _ _)", "(on a a)", true},
    {"(on _ b)", "(on a b)", true},
    {"(on _ b)", "(on a c)", false},
    {"(on ? b)", "(on a b)", true},
    {"(on a)", "(on a b)", false},
    {"(on a b c)", "(on a b)", false},
    {"(?P a b)", "(on a b)", true},
    {"(?P a ?P)", "(on a on)", true},
    {"(?P a ?P)", "(on a b)", false},
    {"(x ?a ?b ?a)", "(x 1 2 1)", true},
    {"(x ?a ?b ?a)", "(x 1 2 3)", false},
    {"(conv KOMO)", "(conv KOMO){ iterations=12 }", true},
    {"(conv KOMO)", "(conv Control)", false},
    {"(pose objA){ z=0 }", "(pose objA){ x=1 z=0 }", true},
    {"(pose objA){ z=0 }", "(pose objA){ z=1 }", false},
    {"(pose objA){ z=0 }", "(pose objA)", false},
    {"(pose _){ tag=\"top\" }", "(pose objB){ tag=\"top\" }", true},
    {"(go reach ?X)=2.5", "(go reach a)=2.5", true},
    {"(go reach ?X)=2.5", "(go reach a)=3", false},
};

std::string describe(const Row& row) {
  return std::string(row.pattern) + " against " + row.fact;
}

/// The outcome of a kernel run whose only fact is `fact`, with `pattern` as its goal or fail.
RunOutcome runWith(const Row& row, bool asGoal) {
  KernelOptions options;
  options.loadBundledPlugins = false;
  options.logStream = nullptr;
  Kernel kernel(options);
  Scenario scenario;
  scenario.file = "agreement.yaml";
  scenario.facts = {parseFact(row.fact)};
  if (asGoal)
    scenario.goal = parseFact(row.pattern);
  else
    scenario.fail = {parseFact(row.pattern)};
  kernel.load(scenario);
  return kernel.run(1.0).outcome;
}

}  // namespace

TEST_SUITE("pattern") {
  TEST_CASE("the compiled pattern itself") {
    for (const Row& row : kRows) {
      INFO(describe(row));
      CHECK(FactPattern::parse(row.pattern).matches(parseFact(row.fact)) == row.expected);
    }
  }

  TEST_CASE("the state: query and isTrue") {
    for (const Row& row : kRows) {
      INFO(describe(row));
      SharedState state;
      state.apply(parseFact(row.fact));
      state.apply(parseFact("(other fact)"));
      const FactPattern pattern = FactPattern::parse(row.pattern);
      CHECK(state.matches(pattern) == row.expected);
      CHECK(state.query(pattern).size() == (row.expected ? 1u : 0u));
    }
  }

  TEST_CASE("the kernel's isTrue and query of tuple patterns") {
    for (const Row& row : kRows) {
      INFO(describe(row));
      KernelOptions options;
      options.loadBundledPlugins = false;
      options.logStream = nullptr;
      Kernel kernel(options);
      Scenario scenario;
      scenario.file = "agreement.yaml";
      scenario.facts = {parseFact(row.fact)};
      kernel.load(scenario);
      CHECK(kernel.isTrue(row.pattern) == row.expected);
      CHECK(kernel.query(row.pattern).size() == (row.expected ? 1u : 0u));
    }
  }

  TEST_CASE("the scenario's goal and fail end a kernel run on the same rows") {
    for (const Row& row : kRows) {
      INFO(describe(row));
      CHECK((runWith(row, true) == RunOutcome::Goal) == row.expected);
      CHECK((runWith(row, false) == RunOutcome::Fail) == row.expected);
    }
  }

  TEST_CASE("the shell's timeline filter hides the same rows") {
    for (const Row& row : kRows) {
      INFO(describe(row));
      TimelineFilter filter;
      filter.hide(parseFact(row.pattern));
      CHECK(filter.hidden(parseFact(row.fact)) == row.expected);
    }
  }

  TEST_CASE("the share section's filter passes the same rows") {
    for (const Row& row : kRows) {
      INFO(describe(row));
      const FactFilter filter({parseFact(row.pattern)});
      const Fact fact = parseFact(row.fact);
      CHECK(filter.matches(fact) == row.expected);
      if (row.expected) CHECK(filter.mayMatch(fact.symbols.front()));
    }
  }
}
