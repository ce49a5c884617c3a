// A scenario's `facts:` (docs/scenario.md): a list of facts or a `|` block of them in the
// original format, held as text and interned straight into a state; every mistake names the
// file, line and column of the bad fact.
#include <doctest/doctest.h>
#include <relact/ConfigNode.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/InputError.h"
#include "core/Scenario.h"
#include "relational/FactParser.h"

using namespace relact::internal;
namespace fs = std::filesystem;

namespace {

/// A scenario file in a fresh temporary folder, removed with the object.
struct ScenarioFile {
  explicit ScenarioFile(const std::string& text)
      : dir(fs::temp_directory_path() / ("relact-facts-" + std::to_string(::getpid()))),
        path((dir / "s.yaml").string()) {
    fs::create_directories(dir);
    std::ofstream(path, std::ios::binary) << text;
  }
  ~ScenarioFile() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
  fs::path dir;
  std::string path;
};

InputError errorOf(const std::string& yaml) {
  ScenarioFile file(yaml);
  try {
    loadScenario(file.path);
  } catch (const InputError& e) {
    CHECK(e.file() == file.path);
    return e;
  }
  FAIL("no InputError for: " << yaml);
  throw;
}

std::vector<std::string> texts(const ScenarioFacts& facts) {
  std::vector<std::string> out;
  for (const Fact& f : facts) out.push_back(toString(f));
  return out;
}

std::vector<std::string> stateOf(const ScenarioFacts& facts) {
  RelationalState state;
  facts.applyTo(state);
  std::vector<std::string> out;
  for (const Fact& f : state.sortedFacts()) out.push_back(toString(f));
  return out;
}

}  // namespace

TEST_SUITE("scenario.facts") {
  TEST_CASE("a facts list is read in order, each item one fact, and applied as the kernel does") {
    ScenarioFile file(
        "facts:\n  - \"(on a b)\"\n  - (clear a)\n  - \"(block a){ size=0.05 }\"\n"
        "  - \"(tag #b)\"\n  - \"(clear a)!\"\n");
    const Scenario s = loadScenario(file.path);
    REQUIRE(s.facts.size() == 5);
    // '#' is no comment inside one fact: the item reads as parseFact reads it.
    CHECK(texts(s.facts) == std::vector<std::string>{"(on a b)", "(clear a)",
                                                     "(block a){ size=0.05 }", "(tag #b)",
                                                     "(clear a)!"});
    CHECK(s.facts[3].symbols == std::vector<std::string>{"tag", "#b"});
    CHECK(stateOf(s.facts) ==
          std::vector<std::string>{"(block a){ size=0.05 }", "(on a b)", "(tag #b)"});
  }

  TEST_CASE("a `|` block holds facts in the original format, several a line, with comments") {
    const Scenario s = loadScenario(std::string(SOURCE_DIR) + "/docs/examples/block_facts.yaml");
    CHECK(s.facts.size() == 8);
    CHECK(toString(s.facts[0]) == "(on a table)");
    CHECK(toString(s.facts[7]) == "(block c){ size=0.04 }");
    const std::vector<std::string> state = stateOf(s.facts);
    CHECK(state.size() == 8);
    CHECK(std::find(state.begin(), state.end(), "(clear c)") != state.end());
  }

  TEST_CASE("a list and a block of the same facts give the same state") {
    std::string list = "facts:\n", block = "facts: |\n";
    for (int i = 0; i < 1000; ++i) {
      const std::string fact = "(next n" + std::to_string(i) + " n" + std::to_string(i + 1) + ")";
      list += "  - \"" + fact + "\"\n";
      block += "  " + fact + "\n";
    }
    ScenarioFile a(list);
    const std::vector<std::string> fromList = stateOf(loadScenario(a.path).facts);
    ScenarioFile b(block);
    CHECK(stateOf(loadScenario(b.path).facts) == fromList);
    CHECK(fromList.size() == 1000);
  }

  TEST_CASE("one fact as a plain scalar still reads as before; a one-line block may hold more") {
    ScenarioFile file("facts: \"(Timer)\"\n");
    const Scenario s = loadScenario(file.path);
    REQUIRE(s.facts.size() == 1);
    CHECK(s.facts[0].symbols == std::vector<std::string>{"Timer"});
    ScenarioFile block("facts: |-\n  (a) (b)\n");
    CHECK(loadScenario(block.path).facts.size() == 2);
  }

  TEST_CASE("a bad fact in a list names its file, line and column") {
    const InputError e = errorOf("name: x\nfacts:\n  - \"(on a b)\"\n  - \"(conv KOMO\"\n");
    CHECK(e.line() == 4);
    CHECK(e.column() == 15);  // the last character of `(conv KOMO`, inside the quotes
    CHECK(e.message() == "facts[1]: fact \"(conv KOMO\": column 10: expected ')'");
    const InputError plain = errorOf("facts:\n  - (a)\n  - (b) (c)\n");
    CHECK(plain.line() == 3);
    CHECK(plain.column() == 9);
    CHECK(plain.message().find("unexpected '(' after the fact") != std::string::npos);
  }

  TEST_CASE("an item that is not a string is refused at its place") {
    const InputError e = errorOf("facts:\n  - \"(a)\"\n  - { b: 1 }\n");
    CHECK(e.line() == 3);
    CHECK(e.column() == 5);
    CHECK(e.message() == "facts[1] must be a string, not a map");
  }

  TEST_CASE("a bad fact in a block names the file line and column of the fact inside it") {
    const InputError e =
        errorOf("name: x\nfacts: |\n  (a) (b)\n  # a comment\n\n    (conv KOMO\n  (c)\n");
    CHECK(e.line() == 6);
    CHECK(e.column() == 14);  // the end of `    (conv KOMO`, where ')' is missing
    CHECK(e.message() == "facts: fact \"(conv KOMO\": expected ')'");
    // `|-` drops the last line break: a one-line block is still a block.
    const InputError oneLine = errorOf("facts: |-\n  (a) (b (c)\n");
    CHECK(oneLine.line() == 2);
    CHECK(oneLine.column() == 10);  // the "(" of (c) in `  (a) (b (c)`
    CHECK(oneLine.message().find("found '('") != std::string::npos);
    const InputError second = errorOf("facts: |\n  (a) (b) (c d) ]\n");
    CHECK(second.line() == 2);
    CHECK(second.column() == 17);
    CHECK(second.message().find("expected '(' to start a fact, found ']'") != std::string::npos);
  }

  TEST_CASE("a fact text of several MB goes in by chunks and gives the state it says") {
    // Over the size at which applyTo interns first and then adds 65536 facts at a time.
    std::string text = "# a long chain\n";
    const int n = 400000;
    for (int i = 0; i < n; ++i) {
      text += "(next n" + std::to_string(i) + " n" + std::to_string(i + 1) + ")";
      text += i % 3 == 0 ? "\n" : " ";
    }
    text += "(at n0){ t=1 } (next n0 n1)! (next n0 n1)=2\n";
    REQUIRE(text.size() > (std::size_t(8) << 20));
    ScenarioFacts facts;
    facts.appendText(text, n + 3, true);
    RelationalState state;
    facts.applyTo(state);
    CHECK(state.size() == std::size_t(n + 1));
    CHECK(state.contains({"next", "n399999", "n400000"}));
    CHECK(state.contains({"next", "n65536", "n65537"}));
    CHECK(state.contains({"at", "n0"}));
    CHECK(state.contains({"next", "n0", "n1"}));  // removed, then added again with a value
  }

  TEST_CASE("facts built in code round-trip through their text") {
    Fact value = parseFact("(go a b)=2.5");
    Fact params = parseFact("(Control pos endeff){ tol=0.01 PD=[1, 1, 1, 10] name=\"a # b\" }");
    ScenarioFacts facts = {value, params, parseFact("(KOMO)!")};
    CHECK(facts.size() == 3);
    const bool same = facts.toVector() == std::vector<Fact>{value, params, parseFact("(KOMO)!")};
    CHECK(same);
    facts.clear();
    CHECK(facts.empty());
    CHECK(facts.begin() == facts.end());
  }
}

TEST_SUITE("config.node") {
  TEST_CASE("a list of scalars keeps each item's text and place; a later map still reads") {
    const relact::ConfigNode root = relact::ConfigNode::parse(
        "l:\n  - a\n  - \"b c\"\n  - { k: 1 }\n  - d\nm: &x [1, 2]\nn: *x\n", "s.yaml", "the doc");
    const std::vector<relact::ConfigNode> items = root["l"].items();
    REQUIRE(items.size() == 4);
    CHECK(items[1].string() == "b c");
    CHECK(items[1].quoted());
    CHECK(items[1].line() == 3);
    CHECK(items[1].column() == 5);
    CHECK(items[2]["k"].integer() == 1);
    CHECK(items[3].string() == "d");
    CHECK(root["n"].numbers() == std::vector<double>{1, 2});
    CHECK(root["m"].describe() == "a list of 2");
    std::vector<std::string> seen;
    root["m"].forEachScalarItem([&](std::size_t index, const relact::ConfigNode::ScalarItem& item) {
      seen.push_back(std::to_string(index) + ":" + std::string(item.text) + "@" +
                     std::to_string(item.line) + ":" + std::to_string(item.column));
    });
    CHECK(seen == std::vector<std::string>{"0:1@6:8", "1:2@6:11"});
  }
}
