#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
#include <relact/testing/Harness.h>

using relact::testing::Harness;

TEST_CASE("Timer converges after its duration, not before") {
  Harness h("kernel: { rate_hz: 100 }\n", {TIMER_PLUGIN});
  h.fact("(Timer){ duration=0.5 }");
  h.tick();
  CHECK(h.isTrue("(running Timer)"));
  h.runFor(0.45);
  CHECK_FALSE(h.isTrue("(conv Timer)"));
  CHECK(h.runUntil("(conv Timer)", 1.0));
  CHECK(h.time() == doctest::Approx(0.5).epsilon(0.03));
  CHECK_FALSE(h.isTrue("(running Timer)"));
}

TEST_CASE("Removing the Timer's fact removes its state fact") {
  Harness h("kernel: { rate_hz: 100 }\n", {TIMER_PLUGIN});
  h.fact("(Timer){ duration=0.1 }");
  REQUIRE(h.runUntil("(conv Timer)", 1.0));
  h.fact("(Timer)!");
  h.tick();
  CHECK_FALSE(h.isTrue("(conv Timer)"));
  CHECK(h.facts().empty());
}

TEST_CASE("A negative duration is an error fact with the message") {
  Harness h("kernel: { rate_hz: 100 }\n", {TIMER_PLUGIN});
  h.fact("(Timer){ duration=-1 }");
  h.tick();
  REQUIRE(h.isTrue("(error Timer)"));
  auto facts = h.query("(error Timer)");
  REQUIRE(facts.size() == 1);
  CHECK(facts[0].find("duration must be a number >= 0") != std::string::npos);
}

TEST_CASE("Two timers with different arguments run side by side") {
  Harness h("kernel: { rate_hz: 100 }\n", {TIMER_PLUGIN});
  h.fact("(Timer short){ duration=0.2 }");
  h.fact("(Timer long){ duration=0.6 }");
  REQUIRE(h.runUntil("(conv Timer short)", 1.0));
  CHECK(h.isTrue("(running Timer long)"));
  CHECK(h.runUntil("(conv Timer long)", 1.0));
}

TEST_CASE("A hot reload rebuilds the Timer for the same fact; its time starts again") {
  Harness h("kernel: { rate_hz: 100 }\n", {TIMER_PLUGIN});
  h.fact("(Timer){ duration=0.5 }");
  h.fact("(unrelated)");
  h.runFor(0.3);
  REQUIRE(h.reload("Timer"));
  CHECK(h.isTrue("(running Timer)"));
  CHECK(h.isTrue("(unrelated)"));
  CHECK(h.query("(Timer)") == std::vector<std::string>{"(Timer){ duration=0.5 }"});
  const double reloadedAt = h.time();
  REQUIRE(h.runUntil("(conv Timer)", 1.0));
  CHECK(h.time() - reloadedAt > 0.4);  // a new instance (else 0.2 s): only facts survive a reload
  bool said = false;
  for (const std::string& line : h.log())
    said = said || line.find("; restarting 1 live instance") != std::string::npos;
  CHECK(said);
  for (const std::string& line : h.log()) CHECK(line.find("1 live instances") == std::string::npos);
}

namespace {
/// The message of (error Timer) after one tick with `fact`; "" when there is none.
std::string errorAfterStarting(const std::string& fact) {
  Harness h("kernel: { rate_hz: 100 }\n", {TIMER_PLUGIN});
  h.fact(fact);
  h.tick();
  const auto errors = h.query("(error Timer)");
  return errors.empty() ? "" : errors.front();
}
}  // namespace

TEST_CASE("A misspelt or mistyped parameter is an error naming the key, the type and the value") {
  const std::string typo = errorAfterStarting("(Timer){ duraton=0.5 }");
  CHECK(typo.find("Timer: unknown parameter duraton=0.5; did you mean duration?") !=
        std::string::npos);
  const std::string text = errorAfterStarting("(Timer){ duration=\"0.5\" }");
  CHECK(text.find("parameter duration must be a number, got \\\"0.5\\\" (a string)") !=
        std::string::npos);
  const std::string array = errorAfterStarting("(Timer){ duration=[0.5] }");
  CHECK(array.find("parameter duration must be a number, got [0.5] (an array)") !=
        std::string::npos);
  CHECK(errorAfterStarting("(Timer){ duration=0.5 }").empty());
}
