#include <doctest/doctest.h>

#include <string>

#include "common/InputError.h"
#include "relational/FactFileLoader.h"
#include "relational/FactParser.h"

using namespace relact::internal;

namespace {

const char* kFacts = R"(# a fact file
(on a b) (on b table)
(conv KOMO){ tol=.01 name="x" } (cost a)=2.5
(on a b)
(clear c) (clear c)!
)";

std::string contents(const RelationalState& state) {
  std::string out;
  for (const Fact& fact : state.sortedFacts()) out += toString(fact) + "\n";
  return out;
}

}  // namespace

TEST_CASE("applyFactText gives the state that parseFacts and apply of each fact give") {
  RelationalState direct, reference;
  CHECK(applyFactText(direct, kFacts, "facts.txt") == 6);  // the repeated (on a b) changes nothing
  for (const Fact& fact : parseFacts(kFacts, "facts.txt")) reference.apply(fact);
  CHECK(contents(direct) == contents(reference));
  CHECK(direct.size() == 4);
  CHECK(direct.find({"clear", "c"}) == nullptr);
  REQUIRE(direct.find({"cost", "a"}));
  CHECK(*direct.find({"cost", "a"})->value == 2.5);
  CHECK(direct.takeChanges().size() == reference.takeChanges().size());
}

TEST_CASE("a malformed fact text is reported as parseFacts reports it, and adds nothing") {
  const std::string text = "(on a b)\n(on b c)\n  (conv KOMO\n(on c d)\n";
  std::string expected;
  try {
    parseFacts(text, "bad.facts");
  } catch (const InputError& e) {
    expected = e.what();
  }
  REQUIRE(!expected.empty());
  RelationalState state;
  try {
    applyFactText(state, text, "bad.facts");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == expected);
    CHECK(e.line() == 3);
    CHECK(e.column() == 12);
  }
  CHECK(state.size() == 0);
  CHECK(state.pendingChanges() == 0);
}

TEST_CASE("applyFactFile names a file it cannot read") {
  RelationalState state;
  CHECK_THROWS_WITH_AS(applyFactFile(state, "/nonexistent/facts.txt"),
                       doctest::Contains("cannot open the file"), InputError);
}

TEST_CASE("a fact text whose index hint is short still gives the state apply gives") {
  // The loader sizes the index from the new symbols it sees at each position. Symbols the state
  // already has, and a symbol under several predicates at one position, are not counted: the
  // index must grow past the hint and stay exact.
  RelationalState direct, reference;
  std::string text;
  for (int i = 0; i < 3000; ++i) {
    std::string a = "a" + std::to_string(i), b = "b" + std::to_string(i);
    text += "(p " + a + " " + b + ") (q " + a + " " + b + ") (r " + b + " " + a + ")\n";
  }
  const std::string first = "(p a0 b0) (s a1 a2 a3 a4 a5 a6 a7 a8 a9 a10)\n";
  applyFactText(direct, first, "first.facts");
  for (const Fact& fact : parseFacts(first, "first.facts")) reference.apply(fact);
  CHECK(applyFactText(direct, text, "many.facts") == 9000 - 1);  // (p a0 b0) was there
  for (const Fact& fact : parseFacts(text, "many.facts")) reference.apply(fact);
  CHECK(contents(direct) == contents(reference));
  CHECK(direct.size() == 9001);
  // Every index bucket answers as the reference's does.
  const std::vector<std::vector<std::string>> patterns{
      {"q", "a17", "?Y"},
      {"r", "?X", "a2999"},
      {"p", "?X", "b5"},
      {"s", "?A", "a2", "?B", "?C", "?D", "?E", "?F", "?G", "?H", "a10"}};
  for (const auto& pattern : patterns) {
    CHECK(direct.query(pattern).size() == 1);
    CHECK(direct.query(pattern).size() == reference.query(pattern).size());
  }
  CHECK(direct.takeChanges().size() == reference.takeChanges().size());
}

TEST_CASE("an empty fact text, or one of comments only, changes nothing") {
  RelationalState state;
  CHECK(applyFactText(state, std::string_view(), "empty.facts") == 0);
  CHECK(applyFactText(state, "# only a comment (not a fact)\n\n", "comments.facts") == 0);
  CHECK(state.size() == 0);
  CHECK(state.pendingChanges() == 0);
}
