// Scenario files: valid ones load; bad ones are InputErrors naming the file and the line.
#include <doctest/doctest.h>

#include "common/InputError.h"
#include "core/Scenario.h"

using namespace relact::internal;

namespace {
std::string data(const char* name) { return std::string(TEST_DATA_DIR) + "/" + name; }

InputError errorOf(const char* file) {
  try {
    loadScenario(data(file));
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no InputError for " << file);
  throw;
}
}  // namespace

TEST_CASE("a valid scenario loads with its settings, facts, rules and goal") {
  Scenario s = loadScenario(data("timer_goal.yaml"));
  CHECK(s.name == "timer_goal");
  CHECK(s.kernel.rateHz == 100);
  CHECK(s.kernel.clock == ClockMode::Lockstep);
  CHECK(s.kernel.timeout == 5);
  REQUIRE(s.facts.size() == 1);
  CHECK(s.facts[0].symbols == std::vector<std::string>{"Timer"});
  REQUIRE(s.goal);
  CHECK(s.goal->tupleString() == "(conv Timer second)");
  CHECK(s.world.IsNull() == true);
}

TEST_CASE("an unknown key names the file, line, column and the known keys") {
  InputError e = errorOf("unknown_key.yaml");
  CHECK(e.file() == data("unknown_key.yaml"));
  CHECK(e.line() == 3);
  CHECK(e.column() == 1);
  CHECK(e.message().find("unknown key 'colour'") != std::string::npos);
  CHECK(e.message().find("kernel") != std::string::npos);
}

TEST_CASE("a wrong type names the key and its line") {
  InputError e = errorOf("wrong_type.yaml");
  CHECK(e.line() == 3);
  CHECK(e.message().find("kernel.rate_hz must be a number") != std::string::npos);
}

TEST_CASE("a malformed fact names its line in the scenario and the column in the fact") {
  InputError e = errorOf("bad_fact.yaml");
  CHECK(e.line() == 4);
  CHECK(e.message().find("(on a b") != std::string::npos);
}

TEST_CASE("an event without an action is an error at its line") {
  InputError e = errorOf("bad_event.yaml");
  CHECK(e.line() == 3);
  CHECK(e.message().find("exactly one of 'move', 'add' or 'remove'") != std::string::npos);
}

TEST_CASE("a missing scenario file is an InputError naming it") {
  InputError e = errorOf("no_such_file.yaml");
  CHECK(e.message().find("no such scenario file") != std::string::npos);
}
