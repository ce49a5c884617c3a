#include <doctest/doctest.h>
#include <relact/ConfigNode.h>

#include <string>

#include "relational/FactParser.h"

using relact::ConfigNode;
using relact::InputError;

TEST_CASE("a facts list longer than the alias budget reads whole, with each item's place") {
  // 260 000 items: more nodes than the 250 000 that aliases may add.
  std::string yaml = "name: big\nfacts:\n";
  const int n = 260000;
  for (int i = 0; i < n; ++i) yaml += "  - \"(next n" + std::to_string(i) + ")\"\n";
  ConfigNode root = ConfigNode::parse(yaml, "big.yaml", "the scenario");
  std::vector<ConfigNode> items = root["facts"].items();
  REQUIRE(items.size() == std::size_t(n));
  CHECK(items.back().line() == n + 2);
  CHECK(items.back().column() == 5);
  CHECK(items.back().quoted());
  CHECK(relact::internal::parseFact(items.back().string()).symbols[1] == "n259999");
}

TEST_CASE("aliases share their anchor's nodes; one inside its own anchor is refused") {
  ConfigNode root = ConfigNode::parse("a: &p [1, 2]\nb: *p\n", "s.yaml", "the scenario");
  CHECK(root["b"].size() == 2);
  CHECK(root["b"][1].number() == 2);
  CHECK_THROWS_WITH_AS(ConfigNode::parse("a: &p [1, *p]\n", "s.yaml", "the scenario"),
                       doctest::Contains("s.yaml:1:"), InputError);
  CHECK_THROWS_WITH_AS(ConfigNode::parse("a: &p [1, *p]\n", "s.yaml", "the scenario"),
                       doctest::Contains("nested too deeply"), InputError);
}

TEST_CASE("a YAML syntax error names its line and column") {
  CHECK_THROWS_WITH_AS(ConfigNode::parse("facts:\n  - \"(a)\"\n  - [b\n", "s.yaml", "the scenario"),
                       doctest::Contains("s.yaml:"), InputError);
}
