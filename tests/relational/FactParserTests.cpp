#include <doctest/doctest.h>

#include <cmath>

#include "common/InputError.h"
#include "relational/FactParser.h"

using namespace relact::internal;

namespace {

Fact roundTrip(const Fact& fact) {
  return parseFact(toString(fact));
}

// Facts compare through this (doctest would stringify them through relact's toString).
bool same(const Fact& a, const Fact& b) {
  INFO(toString(a), " vs ", toString(b));
  return a == b;
}

/// The InputError of parsing `text`, checked to be one.
InputError errorOf(const std::string& text) {
  try {
    parseFact(text, "test");
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no error for " << text);
  return InputError("", 0, 0, "");
}

}  // namespace

TEST_CASE("a plain fact parses into its symbols and prints back") {
  Fact fact = parseFact("  (conv Control pos endeff objA) ");
  CHECK(fact.symbols == std::vector<std::string>{"conv", "Control", "pos", "endeff", "objA"});
  CHECK(fact.params.empty());
  CHECK(!fact.value);
  CHECK(!fact.negated);
  CHECK(toString(fact) == "(conv Control pos endeff objA)");
  CHECK(fact.tupleString() == "(conv Control pos endeff objA)");
}

TEST_CASE("parameters of every type parse and round-trip exactly") {
  Fact fact = parseFact(
      "(Control pos endeff objA){ tol=.01 PD=[1,1,1,10], big=-2e3 name=\"obj \\\"A\\\"\\n\" "
      "alt='single' fast=true slow=false empty=[] tiny=1e-300 third=0.333333333333333314829616256 "
      "}");
  const auto& p = fact.params;
  CHECK(p.number("tol") == 0.01);
  CHECK(p.array("PD") == std::vector<double>{1, 1, 1, 10});
  CHECK(p.number("big") == -2000.0);
  CHECK(p.string("name") == std::string("obj \"A\"\n"));
  CHECK(p.string("alt") == std::string("single"));
  CHECK(p.boolean("fast") == true);
  CHECK(p.boolean("slow") == false);
  CHECK(p.array("empty") == std::vector<double>{});
  CHECK(p.number("tiny") == 1e-300);
  CHECK(p.number("third") == 1.0 / 3.0);
  CHECK(same(roundTrip(fact), fact));
  CHECK(toString(roundTrip(fact)) == toString(fact));
  CHECK(toString(fact).find("tol=0.01") != std::string::npos);
}

TEST_CASE("numbers print so that they read back to the identical double") {
  for (double x : {0.1, 1.0 / 3.0, -2e3, 1e-310, 6.02214076e23, -0.0, 123456789.123456789,
                   std::nextafter(1.0, 2.0)}) {
    Fact fact;
    fact.symbols = {"x"};
    fact.params.set("v", x);
    fact.value = x;
    Fact back = roundTrip(fact);
    CHECK(std::get<double>(*back.params.find("v")) == x);
    CHECK(std::signbit(*back.value) == std::signbit(x));
    CHECK(same(back, fact));
  }
}

TEST_CASE("valued facts and removal marks parse and round-trip") {
  Fact valued = parseFact("(go pickup objA objB)=2.5");
  CHECK(valued.symbols.size() == 4);
  CHECK(valued.value == 2.5);
  CHECK(toString(valued) == "(go pickup objA objB)=2.5");
  Fact removal = parseFact("(KOMO)!");
  CHECK(removal.negated);
  CHECK(removal.symbols == std::vector<std::string>{"KOMO"});
  CHECK(toString(removal) == "(KOMO)!");
  Fact all = parseFact("(go a){ w=1 }=-0.5!");
  CHECK(all.value == -0.5);
  CHECK(all.negated);
  CHECK(all.params.number("w") == 1.0);
  CHECK(same(roundTrip(all), all));
  CHECK(same(parseFact("(go a)=-0.5{ w=1 }!"), all));  // either order of value and parameters
}

TEST_CASE("symbols may hold any character except white space and the syntax characters") {
  Fact fact = parseFact("(on obj-A_1 table/top ?x 3.5 #tag)");
  CHECK(fact.symbols ==
        std::vector<std::string>{"on", "obj-A_1", "table/top", "?x", "3.5", "#tag"});
  CHECK(isSymbol("obj-A_1"));
  CHECK(!isSymbol("a b"));
  CHECK(!isSymbol("a!"));
  CHECK(!isSymbol(""));
}

TEST_CASE("every white space character separates symbols, and UTF-8 letters are symbol text") {
  Fact fact = parseFact("(at\tK\xc3\xbc" "che\vrobot\fx\ry  z)");
  CHECK(fact.symbols == std::vector<std::string>{"at", "K\xc3\xbc" "che", "robot", "x", "y", "z"});
  std::vector<Fact> facts = parseFacts("(a b)\n\t(c d)\n", "f.facts");
  REQUIRE(facts.size() == 2);
  CHECK(facts[1].symbols == std::vector<std::string>{"c", "d"});
  CHECK_THROWS_WITH_AS(parseFacts("(a b)\n (c(d)\n", "f.facts"), doctest::Contains("f.facts:2:"),
                       InputError);
}

TEST_CASE("a malformed fact is an error naming the text and the column") {
  InputError open = errorOf("(conv KOMO");
  CHECK(open.column() == 10);
  CHECK(open.message() == "fact \"(conv KOMO\": column 10: expected ')'");
  CHECK(std::string(open.what()) == "test: fact \"(conv KOMO\": column 10: expected ')'");

  CHECK(errorOf("conv KOMO)").column() == 1);
  CHECK(errorOf("()").message().find("at least one symbol") != std::string::npos);
  InputError badNumber = errorOf("(a){ tol=.0l }");
  CHECK(badNumber.column() == 10);
  CHECK(badNumber.message().find("expected a number") != std::string::npos);
  CHECK(errorOf("(a){ tol }").message().find("expected '='") != std::string::npos);
  CHECK(errorOf("(a){ tol=1 ").message().find("expected '}'") != std::string::npos);
  CHECK(errorOf("(a){ s=\"open }").column() == 8);
  CHECK(errorOf("(a){ v=[1, x] }").column() == 12);
  CHECK(errorOf("(a){ v=1 v=2 }").message().find("given twice") != std::string::npos);
  CHECK(errorOf("(a)=x").column() == 5);
  CHECK(errorOf("(a) (b)").column() == 5);
  CHECK(errorOf("(a b=c)").column() == 5);
  CHECK(errorOf("(a){ s=\"\\q\" }").message().find("unknown escape") != std::string::npos);
}

TEST_CASE("a file of facts skips comments and reports errors at line and column") {
  std::vector<Fact> facts = parseFacts(
      "# the table\n(on a table)  (on b a) # two on one line\n\n(clear b){ h=0.1 }\n", "f.facts");
  REQUIRE(facts.size() == 3);
  CHECK(facts[1].symbols == std::vector<std::string>{"on", "b", "a"});
  CHECK(facts[2].params.number("h") == 0.1);
  try {
    parseFacts("(on a table)\n# fine\n  (conv KOMO\n(x)", "f.facts");
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.file() == "f.facts");
    CHECK(e.line() == 3);
    CHECK(e.column() == 12);
    CHECK(std::string(e.what()).rfind("f.facts:3:12: fact \"(conv KOMO\"", 0) == 0);
  }
}
