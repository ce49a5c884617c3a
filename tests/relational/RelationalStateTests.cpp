#include <doctest/doctest.h>

#include <algorithm>
#include <stdexcept>
#include <thread>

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

TEST_CASE("change events are built when read, also after the state is gone") {
  std::vector<StateChange> changes;
  {
    RelationalState state;
    addAll(state, {"(on a b)", "(on b c){ h=2 }", "(go a)=1.5", "(wide a b c d e)"});
    state.remove({"on", "a", "b"});
    state.remove({"on", "b", "c"});
    state.remove({"wide", "a", "b", "c", "d", "e"});
    changes = state.takeChanges();
  }
  std::vector<std::string> out;
  for (const StateChange& change : changes)
    out.push_back((change.op == ChangeOp::Add ? "+" : "-") + toString(change.fact));
  CHECK(out == Tuple{"+(on a b)", "+(on b c){ h=2 }", "+(go a)=1.5", "+(wide a b c d e)",
                     "-(on a b)", "-(on b c){ h=2 }", "-(wide a b c d e)"});
  // Copies and moves read the same facts; a moved-from event reads as an empty fact.
  std::vector<StateChange> copies = changes;
  CHECK(toString(copies[0].fact) == "(on a b)");
  CHECK(copies[1].fact->params.number("h") == 2.0);
  StateChange moved = std::move(copies[0]);
  CHECK(toString(moved.fact) == "(on a b)");
  CHECK(copies[0].fact->symbols.empty());
  StateChange built{ChangeOp::Add, parseFact("(x y)")};
  CHECK(toString(built.fact) == "(x y)");
}

TEST_CASE("an event's text and predicate, read from its ids, equal the built fact's") {
  RelationalState state;
  addAll(state, {"(on a b)", "(on b c){ h=2 }", "(go a)=1.5", "(wide a b c d e)"});
  state.remove({"on", "a", "b"});
  std::vector<StateChange> changes = state.takeChanges();
  std::vector<StateChange> built = changes;  // copies, read through the Fact
  REQUIRE(changes.size() == 5);
  for (std::size_t i = 0; i < changes.size(); ++i) {
    CAPTURE(i);
    CHECK(changes[i].fact.predicate() == changes[i].fact.get().symbols.front());
    CHECK(built[i].fact.text() == toString(built[i].fact.get()));
  }
  std::vector<StateChange> fresh = changes;  // not read yet: text and predicate from the ids
  CHECK(fresh[0].fact.text() == "(on a b)");
  CHECK(fresh[1].fact.text() == "(on b c){ h=2 }");
  CHECK(fresh[2].fact.text() == "(go a)=1.5");
  CHECK(fresh[4].fact.predicate() == "on");
}

TEST_CASE("an Add event still pending reports the fact as added, not as it is later") {
  RelationalState state;
  state.add(parseFact("(a b)"));
  state.add(parseFact("(a b){ k=1 }"));  // an update before the events are taken
  state.remove({"a", "b"});
  state.add(parseFact("(c d e f)"));  // may reuse the removed fact's slot
  std::vector<std::string> out;
  for (const StateChange& change : state.takeChanges()) out.push_back(toString(change.fact));
  CHECK(out == Tuple{"(a b)", "(a b){ k=1 }", "(a b){ k=1 }", "(c d e f)"});
}

TEST_CASE("a fact read before an update shows the update; dropping parameters is one too") {
  RelationalState state;
  state.add(parseFact("(on a b)"));
  const Fact* read = state.find({"on", "a", "b"});
  REQUIRE(read);
  CHECK(!state.add(parseFact("(on a b)")));  // reading it built it: still no change
  CHECK(state.add(parseFact("(on a b){ h=1 }")));
  CHECK(state.find({"on", "a", "b"}) == read);
  CHECK(read->params.number("h") == 1.0);
  CHECK(state.add(parseFact("(on a b)")));  // back to no parameters: an update
  CHECK(read->params.empty());
  CHECK(!state.add(parseFact("(on a b)")));
  std::vector<std::string> out;
  for (const StateChange& change : state.takeChanges()) out.push_back(toString(change.fact));
  CHECK(out == Tuple{"(on a b)", "(on a b){ h=1 }", "(on a b)"});
}

TEST_CASE("slots freed by facts of one arity hold facts of another") {
  RelationalState state;
  for (int round = 0; round < 3; ++round) {
    for (int i = 0; i < 300; ++i) {
      std::string n = std::to_string(i);
      if (round % 2 == 0)
        state.add(Fact{{"wide", n, "b", "c", "d"}, {}, {}, false});
      else
        state.add(Fact{{"narrow", n}, {}, {}, false});
    }
    CHECK(state.size() == 300);
    CHECK(state.query({"wide", "_", "b", "c", "d"}).size() == (round % 2 == 0 ? 300u : 0u));
    CHECK(state.query({"narrow", "?x"}).size() == (round % 2 == 1 ? 300u : 0u));
    for (int i = 0; i < 300; ++i) {
      std::string n = std::to_string(i);
      CHECK((round % 2 == 0 ? state.remove({"wide", n, "b", "c", "d"})
                            : state.remove({"narrow", n})));
    }
  }
  CHECK(state.size() == 0);
  CHECK(state.takeChanges().size() == 1800);
}

TEST_CASE("concurrent readers that build the same facts get the same Fact objects") {
  RelationalState state;
  for (int i = 0; i < 2000; ++i) state.add(Fact{{"n", std::to_string(i)}, {}, {}, false});
  std::vector<const Fact*> seen[2];
  auto read = [&](int reader) {
    for (int i = 0; i < 2000; ++i) seen[reader].push_back(state.find({"n", std::to_string(i)}));
  };
  std::thread other(read, 1);
  read(0);
  other.join();
  CHECK(seen[0] == seen[1]);
  CHECK(std::count(seen[0].begin(), seen[0].end(), nullptr) == 0);
  CHECK(toString(*seen[1][1999]) == "(n 1999)");
}
