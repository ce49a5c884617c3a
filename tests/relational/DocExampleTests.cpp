// The example of docs/facts-and-rules.md, read from the document itself, so that the
// reference cannot drift from what the code does.
#include <doctest/doctest.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

#include "relational/FactParser.h"
#include "relational/FactPattern.h"
#include "relational/ForwardChainer.h"
#include "relational/RuleParser.h"

using namespace relact::internal;

namespace {

/// The body of the fenced block whose opening line is "```" + tag.
std::string fencedBlock(const std::string& path, const std::string& tag) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in, "cannot open " << path);
  std::string line, body;
  bool inside = false, found = false;
  while (std::getline(in, line)) {
    if (!inside && line == "```" + tag) {
      inside = found = true;
    } else if (inside && line == "```") {
      break;
    } else if (inside) {
      body += line + "\n";
    }
  }
  REQUIRE_MESSAGE(found, "no ```" << tag << " block in " << path);
  return body;
}

}  // namespace

TEST_CASE("the example scenario of docs/facts-and-rules.md runs as documented") {
  std::string doc = std::string(RELACT_SOURCE_DIR) + "/docs/facts-and-rules.md";
  YAML::Node scenario = YAML::Load(fencedBlock(doc, "yaml rules-example"));
  RuleSet rules = parseRulesYaml(scenario["rules"], doc);
  CHECK(rules.size() == 3);
  RelationalState state;
  for (const auto& text : scenario["facts"]) state.add(parseFact(text.as<std::string>(), doc));

  ForwardChainer chainer(rules);
  CHECK(chainer.run(state).fixpoint);
  CHECK(state.contains({"KOMO"}));  // planning started

  // The planner converges: the rules start the trajectory.
  state.add(parseFact("(conv KOMO)"));
  chainer.run(state);
  CHECK(!state.contains({"KOMO"}));
  CHECK(state.contains({"runTrajectory"}));
  const Fact* run = state.find({"runTrajectory"});
  REQUIRE(run);
  CHECK(run->params.number("track_tol") == 0.1);

  // Every move error replans, at most twice (max_fires: 2); each new plan converges again.
  int replans = 0;
  for (int i = 0; i < 4; ++i) {
    state.add(parseFact("(moveerr runTrajectory)"));
    replans += chainer.run(state).firings;
    state.remove({"conv", "KOMO"});
    state.add(parseFact("(conv KOMO)"));
    chainer.run(state);
  }
  CHECK(replans == 2);
  CHECK(state.contains({"moveerr", "runTrajectory"}));

  // The documented outcome, checked line by line.
  std::stringstream expected(fencedBlock(doc, "text rules-example-final-state"));
  std::string line;
  std::vector<std::string> finalState;
  for (const Fact& f : state.sortedFacts()) finalState.push_back(toString(f));
  std::vector<std::string> documented;
  while (std::getline(expected, line))
    if (!line.empty()) documented.push_back(line);
  CHECK(finalState == documented);
}

TEST_CASE("the pattern table of docs/facts-and-rules.md holds for the pattern and the store") {
  std::string doc = std::string(RELACT_SOURCE_DIR) + "/docs/facts-and-rules.md";
  std::istringstream table(fencedBlock(doc, "text patterns-example"));
  std::string line;
  std::getline(table, line);  // the header
  int rows = 0;
  while (std::getline(table, line)) {
    // Columns are separated by two spaces or more; facts have single spaces only.
    std::vector<std::string> columns;
    for (std::size_t at = 0; at < line.size();) {
      std::size_t gap = line.find("  ", at);
      columns.push_back(line.substr(at, gap - at));
      if (gap == std::string::npos) break;
      at = line.find_first_not_of(' ', gap);
    }
    INFO(line);
    REQUIRE(columns.size() == 3);
    REQUIRE((columns[2] == "yes" || columns[2] == "no"));
    const bool expected = columns[2] == "yes";
    const FactPattern pattern = FactPattern::parse(columns[0], doc);
    const Fact fact = parseFact(columns[1], doc);
    CHECK(pattern.matches(fact) == expected);
    RelationalState state;
    state.add(fact);
    CHECK(state.query(pattern).size() == (expected ? 1u : 0u));
    ++rows;
  }
  CHECK(rows >= 10);
}
