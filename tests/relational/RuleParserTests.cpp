#include <doctest/doctest.h>
#include <yaml-cpp/yaml.h>

#include <stdexcept>

#include "common/InputError.h"
#include "relational/FactParser.h"
#include "relational/ForwardChainer.h"
#include "relational/RuleParser.h"

using namespace relact::internal;

namespace {

const std::string kConfigs = std::string(RELACT_SOURCE_DIR) + "/configs/relational/";

InputError textError(const std::string& text) {
  try {
    parseRuleText(text, "bad.g");
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no error for: " << text);
  return InputError("", 0, 0, "");
}

InputError yamlError(const std::string& yaml) {
  try {
    parseRulesYaml(YAML::Load(yaml)["rules"], "bad.yaml");
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no error for: " << yaml);
  return InputError("", 0, 0, "");
}

}  // namespace

TEST_CASE("the original format reads the SPEC's rule unchanged") {
  RuleSet rules = parseRuleText(
      "# comment\nRule { X, Y, { (on X Y) (clear X) } { (on X Y)! (inhand X) } }  # tail\n",
      "spec.g");
  REQUIRE(rules.size() == 1);
  const Rule& rule = rules.rules()[0];
  CHECK(rule.name == "spec.g:2");
  CHECK(rule.vars == std::vector<std::string>{"X", "Y"});
  REQUIRE(rule.conditions.size() == 2);
  CHECK(toString(rule.conditions[1]) == "(clear X)");
  REQUIRE(rule.effects.size() == 2);
  CHECK(rule.effects[0].negated);
  CHECK(toString(rule.effects[1]) == "(inhand X)");
  RelationalState state;
  state.add(parseFact("(on a b)"));
  state.add(parseFact("(clear a)"));
  ForwardChainer(rules).run(state);
  CHECK(state.contains({"inhand", "a"}));
  CHECK(!state.contains({"on", "a", "b"}));
}

TEST_CASE("the blocks-world rule file builds its tower") {
  RuleSet rules = loadRuleFile(kConfigs + "blocks.g");
  CHECK(rules.size() == 5);
  REQUIRE(rules.find("pickup"));
  CHECK(rules.find("pickup")->conditions.size() == 4);
  CHECK(rules.find("putdown")->effects[1].params.boolean("placed") == true);
  RelationalState state;
  for (const Fact& fact : loadFactFile(kConfigs + "blocks.facts")) state.add(fact);
  ChainResult result = ForwardChainer(rules).run(state);
  CHECK(result.fixpoint);
  for (const char* expected :
       {"on a c", "on b a", "on c table", "done a c", "done b a", "clear b", "inhandNil"}) {
    Fact f = parseFact(std::string("(") + expected + ")");
    CHECK_MESSAGE(state.contains(f.symbols), expected);
  }
  for (const char* gone : {"on a b", "clear a", "clear c", "want a", "inhand b"})
    CHECK_MESSAGE(!state.contains(parseFact(std::string("(") + gone + ")").symbols), gone);
}

TEST_CASE("an original-format file may hold facts and named rules") {
  RuleSet rules = parseRuleText("(on a b)\nRule lift { X, { (on X b) } { (up X) } }\n", "m.g");
  CHECK(rules.facts().size() == 1);
  CHECK(rules.rules()[0].name == "lift");
  CHECK(rules.rules()[0].origin == "m.g:2");
}

TEST_CASE("original-format errors carry line and column") {
  InputError unboundVar = textError("Rule { X, Z, { (a X) (b Z)! } {\n  (b X) (c Z) } }");
  CHECK(unboundVar.line() == 2);
  CHECK(unboundVar.column() == 9);
  CHECK(unboundVar.message().find("variable 'Z' in effect (c Z) is not bound") !=
        std::string::npos);
  InputError open = textError("Rule { X, { (a X) } { (b X }");
  CHECK(open.line() == 1);
  CHECK(open.column() == 28);
  CHECK(open.message().find("expected a symbol or ')'") != std::string::npos);
  InputError keyword = textError("\n  Rulez { }");
  CHECK((keyword.line() == 2 && keyword.column() == 3));
  CHECK(keyword.message().find("expected a fact '(...)' or 'Rule {'") != std::string::npos);
  InputError unclosed = textError("Rule { X, { (a X) } { (b X)\n");
  CHECK(unclosed.line() == 2);
  CHECK(unclosed.message().find("expected '}' to close the effect block") != std::string::npos);
  InputError missing = textError("Rule { X }");
  CHECK(missing.column() == 10);
  CHECK_THROWS_AS(loadRuleFile(kConfigs + "no-such-file.g"), InputError);
}

TEST_CASE("YAML rules: unknown keys, wrong types and bad facts are errors at their line") {
  InputError unknown = yamlError(
      "rules:\n  - name: a\n    if: [\"(x)\"]\n    iff: [\"(y)\"]\n    then: [\"(z)\"]\n");
  CHECK(unknown.file() == "bad.yaml");
  CHECK(unknown.line() == 4);
  CHECK(unknown.column() == 5);
  CHECK(unknown.message().find("unknown key 'iff'") != std::string::npos);
  InputError fires = yamlError("rules:\n  - { name: a, then: [\"(z)\"], max_fires: lots }\n");
  CHECK(fires.line() == 2);
  CHECK(fires.message().find("max_fires must be an integer") != std::string::npos);
  InputError fact = yamlError("rules:\n  - name: a\n    then: [\"(ok)\", \"(conv KOMO\"]\n");
  CHECK(fact.line() == 3);
  CHECK(fact.column() == 30);
  CHECK(fact.message().find("rules[0].then[1]: fact \"(conv KOMO\"") != std::string::npos);
  InputError noThen = yamlError("rules:\n  - { name: a, if: [\"(x)\"] }\n");
  CHECK(noThen.message().find("needs 'then'") != std::string::npos);
  InputError unbound =
      yamlError("rules:\n  - { name: a, vars: [A], if: [\"(x)\"], then: [\"(A)!\"] }\n");
  CHECK(unbound.line() == 2);
  CHECK(unbound.message().find("variable 'A'") != std::string::npos);
  InputError twice =
      yamlError("rules:\n  - { name: a, then: [\"(z)\"] }\n  - { name: a, then: [\"(y)\"] }\n");
  CHECK(twice.line() == 3);
  CHECK(yamlError("rules: { name: a }").message().find("must be a list") != std::string::npos);
}

TEST_CASE("YAML rules read the SPEC's example; rule sets merge") {
  RuleSet rules = parseRulesYaml(YAML::Load(R"Y(
rules:
  - name: run_after_plan
    if:   ["(conv KOMO)"]
    then: ["(KOMO)!", "(runTrajectory)"]
  - name: replan_after_move_error
    vars: [A]
    if:   ["(moveerr A)", "(replannable A)"]
    then: ["(A)!", "(KOMO)"]
    max_fires: 3
)Y")["rules"],
                                 "spec.yaml");
  REQUIRE(rules.size() == 2);
  CHECK(rules.rules()[1].maxFires == 3);
  CHECK(rules.rules()[1].origin == "spec.yaml:6");
  RuleSet merged = loadRuleFile(kConfigs + "blocks.g");
  merged.append(std::move(rules));
  CHECK(merged.size() == 7);
  CHECK(merged.rules().back().name == "replan_after_move_error");
  RuleSet clash;
  Rule pickup = *merged.find("pickup");
  clash.add(pickup);
  CHECK_THROWS_AS(merged.append(std::move(clash)), std::invalid_argument);
}
