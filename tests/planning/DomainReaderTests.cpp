// The .g domain reader: what it reads from the original format, and errors with file:line:col.
#include "PlanningTestSupport.h"
#include "common/InputError.h"

using namespace relact::internal;
using namespace relact::internal::testing;

namespace {

/// The InputError of parsing `text` as "bad.g".
InputError errorOf(const std::string& text) {
  try {
    parseDomain(text, "bad.g");
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no error for: " << text);
  return InputError("", 0, 0, "");
}

}  // namespace

TEST_SUITE("planning.reader") {
  TEST_CASE("a domain in the original format: symbols, START_STATE, rules, REWARD, FOL_World") {
    auto domain = domainFile("two_actions.g");
    CHECK(domain->startState.size() == 2);
    REQUIRE(domain->decisionRules.size() == 2);
    CHECK(domain->decisionRules[0].name == "quickGrasp");
    CHECK(domain->decisionRules[0].variables == std::vector<std::string>{"H", "O"});
    REQUIRE(domain->worldRules.size() == 3);
    CHECK(domain->worldRules[0].outcomes.size() == 2);
    CHECK(domain->worldRules[0].probabilities == std::vector<double>{0.8, 0.2});
    CHECK(domain->worldRules[1].probabilities == std::vector<double>{1.0});
    REQUIRE(domain->rewards.size() == 1);
    CHECK(domain->rewards[0].leaves[0].reward == 10);
    CHECK(domain->parameters.maxHorizon == 20);
    CHECK(domain->parameters.gamma == 0.9);
  }

  TEST_CASE("separators, comments, negation, values and the defaults of FOL_World") {
    Domain d = parseDomain(
        "# a comment\n"
        "a, b; c   # declarations may carry comments\n"
        "START_STATE { (a b)=2.5, (c); }\n"
        "DecisionRule go { X; Y, { (a X) (c Y)! } { (a b)! (c b)=1 } }\n",
        "ok.g");
    CHECK(d.declared.size() == 3);
    REQUIRE(d.startState.size() == 2);
    CHECK(*d.startState[0].value == 2.5);
    const DomainRule& rule = d.decisionRules.at(0);
    CHECK(rule.conditions[1].negated);
    CHECK(rule.outcomes[0][0].negated);
    CHECK(*rule.outcomes[0][1].value == 1);
    CHECK(d.parameters.hasWait);
    CHECK(d.parameters.gamma == 0.9);
    CHECK(d.parameters.stepCost == 0.1);
    CHECK(d.parameters.timeCost == 1);
    CHECK(d.parameters.deadEndCost == 100);
    CHECK(d.parameters.maxHorizon == 100);
  }

  TEST_CASE("errors name the file, the line and the column") {
    struct Case {
      const char* text;
      int line, column;
      const char* message;
    };
    const Case cases[] = {
        {"a\nSTART_STATE { (a b) }\n", 2, 15, "symbol 'b' is not declared"},
        {"a\nRule { X, { (a X) } { (a Y) } }\n", 2, 23, "symbol 'Y' is not declared"},
        {"a b\nRule { X, { (a X)! } { (b X) } }\n", 2, 24,
         "variable 'X' in an effect is not bound by any positive condition"},
        {"a\nRule { { (a) } { (a)! } { } p=[0.5 0.4] }\n", 2, 29, "p sums to 0.9"},
        {"a\nRule { { (a) } { (a)! } { } }\n", 2, 29, "2 effect blocks but no p=[...]"},
        {"a\nRule { { (a) } { (a)! } { } p=[1] }\n", 2, 29, "p has 1 entries for 2 effect blocks"},
        {"FOL_World{ gamma=0.9\n  speed=2 }\n", 2, 3, "unknown FOL_World parameter 'speed'"},
        {"a\nSTART_STATE { (a)\n", 3, 1, "expected '}' to close the START_STATE block"},
        {"a\nSTART_STATE { (a }\n", 2, 18, "expected a symbol or ')'"},
        {"a\nDecisionRule { { (a) } { } }\n", 2, 14, "a DecisionRule needs a name"},
        {"a\nSTART_STATE { (a){ speed=2 }=1 }\n", 2, 15, "unknown parameter 'speed'"},
        {"a\n(a)\n", 2, 1, "a fact outside START_STATE"},
        {"a\nREWARD { tree { leaf { { (a) } } } }\n", 2, 22, "a leaf needs r=NUMBER"},
        {"a\nRule { { (a)=x } { } }\n", 2, 14, "expected a number"},
        {"a\nSTART_STATE { (a)=inf }\n", 2, 15, "must be a finite number"},
    };
    for (const Case& c : cases) {
      CAPTURE(c.text);
      InputError e = errorOf(c.text);
      CHECK(e.file() == "bad.g");
      CHECK(e.line() == c.line);
      CHECK(e.column() == c.column);
      CHECK_MESSAGE(e.message().find(c.message) != std::string::npos, e.what());
    }
  }

  TEST_CASE("a missing file is an InputError naming it") {
    CHECK_THROWS_WITH_AS(loadDomain("/nonexistent/tasks.g"),
                         doctest::Contains("/nonexistent/tasks.g"), InputError);
  }
}
