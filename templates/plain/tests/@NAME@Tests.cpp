// The doctest suite of @NAME@: a real kernel (relact::testing::Harness) drives the plugin built
// next to this file, tick by tick in simulated time.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
#include <relact/testing/Harness.h>

#include <string>
#include <vector>

using relact::testing::Harness;

namespace {

const char* kScenario = "kernel: { rate_hz: 100 }\n";

bool anyLineContains(const std::vector<std::string>& lines, const std::string& text) {
  for (const std::string& line : lines)
    if (line.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("@NAME@ converges after its duration, not before") {
  Harness h(kScenario, {@NAME_UPPER@_PLUGIN});
  h.fact("(@NAME@){ duration=0.5 }");
  h.tick();
  CHECK(h.isTrue("(running @NAME@)"));
  h.runFor(0.45);
  CHECK_FALSE(h.isTrue("(conv @NAME@)"));
  CHECK(h.runUntil("(conv @NAME@)", 1.0));
  CHECK(h.time() == doctest::Approx(0.5).epsilon(0.03));
  CHECK_FALSE(h.isTrue("(running @NAME@)"));
}

TEST_CASE("@NAME@ pauses while (hold @NAME@) holds") {
  Harness h(kScenario, {@NAME_UPPER@_PLUGIN});
  h.fact("(@NAME@){ duration=0.2 }");
  h.tick();
  h.fact("(hold @NAME@)");
  h.runFor(0.5);
  CHECK(h.isTrue("(running @NAME@)"));
  h.fact("(hold @NAME@)!");
  CHECK(h.runUntil("(conv @NAME@)", 0.3));
}

TEST_CASE("A duration that is not a number > 0 is an error fact naming the parameter") {
  Harness h(kScenario, {@NAME_UPPER@_PLUGIN});
  h.fact("(@NAME@){ duration=-1 }");
  h.tick();
  REQUIRE(h.isTrue("(error @NAME@)"));
  auto facts = h.query("(error @NAME@)");
  REQUIRE(facts.size() == 1);
  CHECK(facts[0].find("parameter duration must be a number > 0") != std::string::npos);
}

TEST_CASE("A misspelt or mistyped parameter is an error naming the key, the type and the value") {
  Harness h(kScenario, {@NAME_UPPER@_PLUGIN});
  CHECK(h.startError("(@NAME@){ duraton=0.5 }").find("unknown parameter duraton=0.5") !=
        std::string::npos);
  CHECK(h.startError("(@NAME@){ duration=\"0.5\" }") ==
        "@NAME@: parameter duration must be a number, got \"0.5\" (a string)");
  CHECK(h.startError("(@NAME@){ duration=0.5 }").empty());
}

TEST_CASE("Ctrl+C aborts @NAME@ and the kernel goes on") {
  Harness h(kScenario, {@NAME_UPPER@_PLUGIN});
  h.fact("(@NAME@){ duration=5 }");
  h.runFor(0.1);
  h.interrupt();
  h.tick();
  CHECK(h.isTrue("(abort @NAME@)"));
  CHECK(anyLineContains(h.log(), "interrupted after"));
  h.runFor(0.1);
  CHECK(h.isTrue("(abort @NAME@)"));
}

TEST_CASE("Removing the fact runs the destructor and removes the state fact") {
  Harness h(kScenario, {@NAME_UPPER@_PLUGIN});
  h.fact("(@NAME@){ duration=0.1 }");
  REQUIRE(h.runUntil("(conv @NAME@)", 1.0));
  CHECK_FALSE(anyLineContains(h.log(), "stopped after"));
  h.fact("(@NAME@)!");
  h.tick();
  CHECK(h.facts().empty());
  CHECK(anyLineContains(h.log(), "stopped after"));
}

TEST_CASE("A hot reload rebuilds @NAME@ from its file for the same fact; other facts stay") {
  Harness h(kScenario, {@NAME_UPPER@_PLUGIN});
  h.fact("(@NAME@){ duration=5 }");
  h.fact("(hold @NAME@)");
  h.runFor(0.1);
  REQUIRE(h.reload("@NAME@"));  // what rebuilding the plugin while a scenario runs does
  CHECK(h.isTrue("(running @NAME@)"));
  CHECK(h.isTrue("(hold @NAME@)"));
  CHECK(h.query("(@NAME@)") == std::vector<std::string>{"(@NAME@){ duration=5 }"});
}
