// docs/sensors.md's example scenario, read out of the document and run with both sensors, so
// that the documentation stays true; configs/examples/sensors.yaml is the same scenario.
#include <doctest/doctest.h>
#include <relact/testing/Harness.h>

#include <fstream>
#include <sstream>
#include <string>

using relact::testing::Harness;
using relact::testing::HarnessOptions;

namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in, "cannot read " << path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The fenced block that starts with "```yaml TAG".
std::string fencedBlock(const std::string& doc, const std::string& tag) {
  const std::string open = "```yaml " + tag + "\n";
  auto begin = doc.find(open);
  REQUIRE_MESSAGE(begin != std::string::npos, "no " << open << " block");
  begin += open.size();
  const auto end = doc.find("```", begin);
  REQUIRE(end != std::string::npos);
  return doc.substr(begin, end - begin);
}

/// The scenario's goal fact: the text of its `goal: "..."` line.
std::string goalOf(const std::string& scenario) {
  const std::string key = "\ngoal: \"";
  auto at = scenario.find(key);
  REQUIRE_MESSAGE(at != std::string::npos, "the example has no goal: \"...\" line");
  at += key.size();
  return scenario.substr(at, scenario.find('"', at) - at);
}

}  // namespace

TEST_CASE("docs/sensors.md: the example scenario reaches its goal") {
  const std::string example =
      fencedBlock(readFile(std::string(RELACT_SOURCE_DIR) + "/docs/sensors.md"), "sensors-example");
  CHECK(readFile(std::string(RELACT_CONFIGS_DIR) + "/examples/sensors.yaml").find(example) !=
        std::string::npos);
  HarnessOptions o;
  o.baseDir = std::string(RELACT_CONFIGS_DIR) + "/examples";
  Harness h(example, {OBJECTDETECTOR_PLUGIN, CONTACTSENSOR_PLUGIN, CONTROL_PLUGIN}, o);
  REQUIRE(h.runUntil(goalOf(example), 10.0));
  CHECK(h.isTrue("(on objA table)"));
  CHECK(h.isTrue("(contact link7 wall)"));
  CHECK(h.isTrue("(pose objA)"));
}
