// The scenario's timed events on their own: due at a kernel time or a delay after a fact first
// holds, each fired once, in the scenario's order.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "core/ScriptedEvents.h"
#include "relational/FactParser.h"

using namespace relact::internal;

namespace {

ScriptedEvent addAt(double at, const std::string& text) {
  ScriptedEvent e;
  e.at = at;
  e.fact = parseFact(text, "test");
  return e;
}

ScriptedEvent addAfter(const std::string& when, double after, const std::string& text) {
  ScriptedEvent e;
  e.when = parseFact(when, "test");
  e.after = after;
  e.fact = parseFact(text, "test");
  return e;
}

struct Fixture {
  SharedState state;
  std::vector<std::string> log;
  Logger logger{[] { return 0.0; }};
  ScriptedEvents events{state, logger};
  Fixture() {
    logger.setStream(nullptr);
    logger.setSink([this](const std::string& line) { log.push_back(line); });
  }
  bool holds(const std::string& text) { return state.contains(parseFact(text, "test").symbols); }
};

}  // namespace

TEST_CASE("an event with `at` fires at the first call at or after its time, once") {
  Fixture f;
  f.events.schedule({addAt(0.02, "(door open)"), addAt(0.03, "(door open)!")}, "s.yaml", nullptr);
  f.events.fireDue(0.01);
  CHECK_FALSE(f.holds("(door open)"));
  CHECK(f.events.pending());
  f.events.fireDue(0.02);
  CHECK(f.holds("(door open)"));
  f.state.apply(parseFact("(door open)!", "test"));
  f.events.fireDue(0.025);
  CHECK_FALSE(f.holds("(door open)"));  // not fired again
  f.events.fireDue(0.05);
  CHECK_FALSE(f.events.pending());
}

TEST_CASE("an event with `when` is armed when its fact first holds and fires `after` later") {
  Fixture f;
  f.events.schedule({addAfter("(grasped ?X)", 0.5, "(lift)")}, "s.yaml", nullptr);
  f.events.fireDue(1.0);
  CHECK(f.events.pending());
  f.state.apply(parseFact("(grasped cup)", "test"));
  f.events.fireDue(1.1);  // armed at 1.1
  f.state.apply(parseFact("(grasped cup)!", "test"));
  f.events.fireDue(1.5);
  CHECK_FALSE(f.holds("(lift)"));
  f.events.fireDue(1.6);  // the fact went away meanwhile: an armed event still fires
  CHECK(f.holds("(lift)"));
  CHECK_FALSE(f.events.pending());
}

TEST_CASE("moving an object without a world is reported with the scenario's file and line") {
  Fixture f;
  ScriptedEvent move;
  move.at = 0.0;
  move.moveObject = "cup";
  move.line = 12;
  f.events.schedule({move}, "scene.yaml", nullptr);
  f.events.fireDue(0.0);
  REQUIRE(f.log.size() == 1);
  CHECK(f.log[0].find("events: scene.yaml:12: cannot move 'cup': the scenario has no world") !=
        std::string::npos);
  CHECK_FALSE(f.events.pending());
}
