#include <doctest/doctest.h>

#include <algorithm>
#include <stdexcept>

#include "relational/FactParser.h"
#include "relational/RelationalState.h"

using namespace relact::internal;

namespace {

using Tuple = std::vector<std::string>;

std::vector<std::string> texts(const std::vector<const Fact*>& facts) {
  std::vector<std::string> out;
  for (const Fact* f : facts) out.push_back(toString(*f));
  std::sort(out.begin(), out.end());
  return out;
}

void addAll(RelationalState& state, std::initializer_list<const char*> facts) {
  for (const char* text : facts) state.add(parseFact(text));
}

}  // namespace

TEST_CASE("the store adds, updates, finds and removes facts by tuple") {
  RelationalState state;
  CHECK(state.add(parseFact("(on a b)")));
  CHECK(!state.add(parseFact("(on a b)")));  // identical: no change
  CHECK(state.size() == 1);
  CHECK(state.contains({"on", "a", "b"}));
  CHECK(!state.contains({"on", "b", "a"}));
  CHECK(!state.contains({"on", "a"}));
  CHECK(!state.contains({"unknownSymbol"}));
  CHECK(state.add(parseFact("(on a b){ h=2 }")));  // same tuple, new parameters: an update
  CHECK(state.size() == 1);
  REQUIRE(state.find({"on", "a", "b"}));
  CHECK(state.find({"on", "a", "b"})->params.number("h") == 2.0);
  CHECK(state.add(parseFact("(on a b)=3")));
  CHECK(state.find({"on", "a", "b"})->value == 3.0);
  CHECK(state.remove({"on", "a", "b"}));
  CHECK(!state.remove({"on", "a", "b"}));
  CHECK(state.size() == 0);
  CHECK(state.find({"on", "a", "b"}) == nullptr);
  CHECK(state.apply(parseFact("(x y)")));
  CHECK(state.apply(parseFact("(x y)!")));
  CHECK(!state.contains({"x", "y"}));
  CHECK_THROWS_AS(state.add(Fact{{"bad symbol"}, {}, {}, false}), std::invalid_argument);
}

TEST_CASE("pointers to facts stay valid while other facts come and go") {
  RelationalState state;
  state.add(parseFact("(keep me)"));
  const Fact* kept = state.find({"keep", "me"});
  for (int i = 0; i < 5000; ++i) state.add(parseFact("(n " + std::to_string(i) + ")"));
  for (int i = 0; i < 5000; i += 2) state.remove({"n", std::to_string(i)});
  CHECK(state.find({"keep", "me"}) == kept);
  CHECK(toString(*kept) == "(keep me)");
  CHECK(state.size() == 2501);
  for (int i = 0; i < 5000; ++i) CHECK(state.contains({"n", std::to_string(i)}) == (i % 2 == 1));
}

TEST_CASE("queries match constants, wildcards and repeated variables through the indexes") {
  RelationalState state;
  addAll(state, {"(on a b)", "(on b c)", "(on c c)", "(on a table)", "(clear a)", "(in a b)",
                 "(on a b c)"});
  CHECK(texts(state.query({"on", "a", "_"})) == Tuple{"(on a b)", "(on a table)"});
  CHECK(texts(state.query({"on", "?x", "c"})) == Tuple{"(on b c)", "(on c c)"});
  CHECK(texts(state.query({"on", "?x", "?x"})) == Tuple{"(on c c)"});
  CHECK(texts(state.query({"?p", "a", "b"})) == Tuple{"(in a b)", "(on a b)"});
  CHECK(texts(state.query({"_", "a"})) == Tuple{"(clear a)"});
  CHECK(state.query({"on", "_", "_"}).size() == 4);  // arity is part of the pattern
  CHECK(state.query({"on", "nothing", "_"}).empty());
  CHECK(state.query({"off", "_", "_"}).empty());
  state.remove({"on", "b", "c"});
  CHECK(texts(state.query({"on", "?x", "c"})) == Tuple{"(on c c)"});
}

TEST_CASE("index buckets stay consistent under removal of facts in the middle") {
  RelationalState state;
  for (int i = 0; i < 100; ++i)
    state.add(Fact{{"edge", "hub", "n" + std::to_string(i)}, {}, {}, false});
  for (int i = 0; i < 100; i += 3) state.remove({"edge", "hub", "n" + std::to_string(i)});
  auto hub = state.query({"edge", "hub", "?y"});
  CHECK(hub.size() == 66);
  for (const Fact* f : hub) CHECK(std::stoi(f->symbols[2].substr(1)) % 3 != 0);
  CHECK(state.query({"edge", "_", "n5"}).size() == 1);
  CHECK(state.query({"edge", "_", "n6"}).empty());
}

TEST_CASE("change events report adds, updates and removals in order") {
  RelationalState state;
  state.add(parseFact("(a)"));
  state.add(parseFact("(a)"));  // no change, no event
  state.add(parseFact("(b){ x=1 }"));
  state.add(parseFact("(b){ x=2 }"));
  state.remove({"a"});
  state.remove({"a"});
  CHECK(state.pendingChanges() == 4);
  std::vector<StateChange> changes = state.takeChanges();
  REQUIRE(changes.size() == 4);
  CHECK((changes[0].op == ChangeOp::Add && toString(changes[0].fact) == "(a)"));
  CHECK((changes[1].op == ChangeOp::Add && toString(changes[1].fact) == "(b){ x=1 }"));
  CHECK((changes[2].op == ChangeOp::Add && toString(changes[2].fact) == "(b){ x=2 }"));
  CHECK((changes[3].op == ChangeOp::Remove && toString(changes[3].fact) == "(a)"));
  CHECK(state.pendingChanges() == 0);
  CHECK(state.takeChanges().empty());
}

TEST_CASE("sortedFacts lists every fact sorted by its text") {
  RelationalState state;
  addAll(state, {"(z)", "(a b){ k=1 }", "(m)=2", "(a a)"});
  std::vector<Fact> facts = state.sortedFacts();
  std::vector<std::string> out;
  for (const Fact& f : facts) out.push_back(toString(f));
  CHECK(out == Tuple{"(a a)", "(a b){ k=1 }", "(m)=2", "(z)"});
}
