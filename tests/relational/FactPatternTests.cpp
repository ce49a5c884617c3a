#include <doctest/doctest.h>

#include "common/InputError.h"
#include "relational/FactParser.h"
#include "relational/FactPattern.h"
#include "relational/RelationalState.h"

using namespace relact::internal;

namespace {

bool matches(const char* pattern, const char* fact) {
  return FactPattern::parse(pattern).matches(parseFact(fact));
}

bool unify(const FactPattern& a, const FactPattern& b) {
  CHECK(a.canUnify(b) == b.canUnify(a));  // unification is symmetric
  return a.canUnify(b);
}

}  // namespace

TEST_CASE("a pattern binds ?variables; a repeated one must stand for the same symbol") {
  CHECK(matches("(on ?X ?Y)", "(on a b)"));
  CHECK(matches("(on ?X ?X)", "(on a a)"));
  CHECK_FALSE(matches("(on ?X ?X)", "(on a b)"));
  CHECK(matches("(?P a ?P)", "(on a on)"));
  CHECK_FALSE(matches("(?P a ?P)", "(on a b)"));
  CHECK(matches("(x ?a ?b ?a)", "(x 1 2 1)"));
  CHECK_FALSE(matches("(x ?a ?b ?a)", "(x 1 2 3)"));

  const auto bound = FactPattern::parse("(on ?X ?Y ?X)").match(parseFact("(on a b a)"));
  REQUIRE(bound);
  CHECK(*bound == PatternBindings{{"?X", "a"}, {"?Y", "b"}});
  CHECK_FALSE(FactPattern::parse("(on ?X ?Y ?X)").match(parseFact("(on a b c)")));
}

TEST_CASE("_ and a bare ? match any symbol, each place on its own") {
  CHECK(matches("(on _ _)", "(on a b)"));
  CHECK(matches("(on _ b)", "(on a b)"));
  CHECK_FALSE(matches("(on _ b)", "(on a c)"));
  CHECK(matches("(on ? ?)", "(on a b)"));
  CHECK(FactPattern::parse("(on _ ?)").match(parseFact("(on a b)"))->empty());
  CHECK(matches("(_ a)", "(clear a)"));
}

TEST_CASE("a pattern matches facts of its own arity only") {
  CHECK_FALSE(matches("(on _)", "(on a b)"));
  CHECK_FALSE(matches("(on _ _ _)", "(on a b)"));
  CHECK_FALSE(FactPattern().matches(parseFact("(on a b)")));
  CHECK_FALSE(FactPattern().matches(std::vector<std::string>{}));
}

TEST_CASE("parameters and a value the pattern gives must be equal; others are not looked at") {
  CHECK(matches("(conv KOMO)", "(conv KOMO){ iterations=12 }"));
  CHECK_FALSE(matches("(conv KOMO)", "(go KOMO)=2"));
  CHECK(matches("(pose objA){ z=0 }", "(pose objA){ x=1 z=0 }"));
  CHECK_FALSE(matches("(pose objA){ z=0 }", "(pose objA){ z=1 }"));
  CHECK_FALSE(matches("(pose objA){ z=0 }", "(pose objA)"));
  CHECK_FALSE(matches("(pose objA){ z=0 }", "(pose objA){ z=\"0\" }"));
  CHECK(matches("(go reach ?X)=2.5", "(go reach a)=2.5"));
  CHECK_FALSE(matches("(go reach ?X)=2.5", "(go reach a)=3"));
  CHECK_FALSE(matches("(go reach ?X)=2.5", "(go reach a)"));
  // A bare tuple has no parameters: only a pattern without any matches it.
  CHECK(FactPattern::parse("(pose _)").matches(std::vector<std::string>{"pose", "a"}));
  CHECK_FALSE(FactPattern::parse("(pose _){ z=0 }").matches(std::vector<std::string>{"pose", "a"}));
}

TEST_CASE("a removal mark is not part of the pattern; a malformed pattern is an InputError") {
  CHECK(matches("(on a b)!", "(on a b)"));
  CHECK_FALSE(FactPattern::parse("(on a b)!").fact().negated);
  CHECK_THROWS_WITH_AS(FactPattern::parse("(on a", "goal"), doctest::Contains("expected ')'"),
                       InputError);
}

TEST_CASE("a rule's declared variables act as variables; the predicate is known when constant") {
  const FactPattern effect(parseFact("(A X)"), {"A", "X"});
  CHECK(effect.predicate() == nullptr);
  CHECK(effect.variableCount() == 2);
  CHECK(effect.matches(parseFact("(KOMO b)")));
  REQUIRE(FactPattern::parse("(conv _)").predicate());
  CHECK(*FactPattern::parse("(conv _)").predicate() == "conv");
  CHECK_FALSE(FactPattern::parse("(conv KOMO)").hasVariables());
  CHECK(FactPattern::parse("(conv _)").hasVariables());
  CHECK(FactPattern::mayMatchPredicate(parseFact("(?S KOMO)"), "conv"));
  CHECK(FactPattern::mayMatchPredicate(parseFact("(_ KOMO)"), "conv"));
  CHECK_FALSE(FactPattern::mayMatchPredicate(parseFact("(error KOMO)"), "conv"));
}

TEST_CASE("two patterns unify when some fact could match both") {
  const auto p = [](const char* text) { return FactPattern::parse(text); };
  CHECK(unify(p("(on ?X b)"), p("(on a ?Y)")));
  CHECK_FALSE(unify(p("(on ?X ?X)"), p("(on a b)")));
  CHECK(unify(p("(on ?X ?X)"), p("(on ?A ?B)")));
  CHECK(unify(p("(on ?X ?X)"), p("(on a ?B)")));
  CHECK_FALSE(unify(p("(on ?X ?X c)"), p("(on a ?B ?B)")));  // X = a = B = c: no
  CHECK(unify(p("(on ?X ?X a)"), p("(on a ?B ?B)")));
  CHECK(unify(p("(on _ _)"), p("(on a b)")));
  CHECK_FALSE(unify(p("(on _)"), p("(on a b)")));
  CHECK_FALSE(unify(p("(on a)"), p("(in a)")));
  const FactPattern effect(parseFact("(Go A B)"), {"A", "B"});
  CHECK(unify(p("(Go ?X ?X)"), effect));
  CHECK_FALSE(unify(p("(Go ?X ?X)"), FactPattern(parseFact("(Go A b)"), {"B"})));
}

TEST_CASE("the store answers a compiled pattern: repeated variables, parameters, a value") {
  RelationalState state;
  for (const char* text : {"(on a a)", "(on a b)", "(pose objA){ z=0 }", "(pose objB){ z=1 }",
                           "(go reach a)=2.5", "(go reach b)=3"})
    state.add(parseFact(text));
  auto count = [&](const char* pattern) { return state.query(FactPattern::parse(pattern)).size(); };
  CHECK(count("(on ?X ?X)") == 1);
  CHECK(count("(on ?X ?Y)") == 2);
  CHECK(count("(on _ b)") == 1);
  CHECK(count("(?P a a)") == 1);
  CHECK(count("(pose _){ z=0 }") == 1);
  CHECK(count("(pose _)") == 2);
  CHECK(count("(go reach _)=3") == 1);
  CHECK(count("(nothing _)") == 0);
  CHECK(state.matches(FactPattern::parse("(pose objA){ z=0 }")));
  CHECK_FALSE(state.matches(FactPattern::parse("(pose objA){ z=1 }")));
  CHECK(state.matches(FactPattern::parse("(on a b)")));
  CHECK_FALSE(state.matches(FactPattern::parse("(on b a)")));
  // The tuple form is the same pattern without parameters.
  CHECK(state.query(std::vector<std::string>{"on", "?X", "?X"}).size() == 1);
  CHECK(state.query(std::vector<std::string>{"on", "?", "b"}).size() == 1);
}
