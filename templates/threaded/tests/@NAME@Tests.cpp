// The doctest suite of @NAME@: a real kernel (relact::testing::Harness) drives the plugin built
// next to this file, tick by tick in simulated time. In lockstep a tick waits for a running
// worker (up to kernel.worker_wait wall seconds), so the results do not depend on machine speed.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
#include <relact/testing/Harness.h>

#include <string>
#include <vector>

using relact::testing::Harness;

namespace {

const char* kScenario = "kernel: { rate_hz: 100 }\n";
// So many terms that the worker runs until it is stopped.
const char* kEndless = "(@NAME@){ terms=1e15 }";

bool anyLineContains(const std::vector<std::string>& lines, const std::string& text) {
  for (const std::string& line : lines)
    if (line.find(text) != std::string::npos) return true;
  return false;
}

double resultValue(const Harness& h) {
  auto facts = h.query("(result @NAME@)");
  REQUIRE(facts.size() == 1);
  auto at = facts[0].find("value=");
  REQUIRE(at != std::string::npos);
  return std::stod(facts[0].substr(at + 6));
}

}  // namespace

TEST_CASE("@NAME@ sums on the worker, sets its result and converges") {
  Harness h(kScenario, {@NAME_UPPER@_PLUGIN});
  h.fact("(@NAME@){ terms=100000 }");
  REQUIRE(h.runUntil("(conv @NAME@)", 1.0));
  // The sum of 1/k² up to N falls short of π²/6 by 1/N - 1/(2N²) + ...
  const double pi = 3.14159265358979323846;
  CHECK(resultValue(h) == doctest::Approx(pi * pi / 6 - 1e-5).epsilon(1e-9));
  h.fact("(@NAME@)!");
  h.tick();
  CHECK(anyLineContains(h.log(), "@NAME@: done"));
}

TEST_CASE("Ctrl+C stops the worker: abort, no result, the kernel goes on") {
  Harness h(kScenario, {@NAME_UPPER@_PLUGIN});
  h.fact(kEndless);
  h.tick();
  REQUIRE(h.isTrue("(running @NAME@)"));
  h.interrupt();
  h.tick();
  CHECK(h.isTrue("(abort @NAME@)"));
  CHECK(anyLineContains(h.log(), "interrupted, stopping the worker"));
  h.runFor(0.1);
  CHECK(h.isTrue("(abort @NAME@)"));
  CHECK(h.query("(result @NAME@)").empty());
}

TEST_CASE("Removing the fact while the worker runs stops it and runs the destructor") {
  // A short worker_wait: the tick that removes the fact does not wait long for the worker.
  Harness h("kernel: { rate_hz: 100, worker_wait: 0.05 }\n", {@NAME_UPPER@_PLUGIN});
  h.fact(kEndless);
  h.tick();
  REQUIRE(h.isTrue("(running @NAME@)"));
  h.fact("(@NAME@)!");
  h.tick();
  CHECK(h.facts().empty());
  CHECK(anyLineContains(h.log(), "@NAME@: stopped before the end"));
}

TEST_CASE("terms that is not a whole number > 0 is an error fact naming the parameter") {
  Harness h(kScenario, {@NAME_UPPER@_PLUGIN});
  h.fact("(@NAME@ half){ terms=2.5 }");
  h.fact("(@NAME@ zero){ terms=0 }");
  h.tick();
  auto half = h.query("(error @NAME@ half)");
  REQUIRE(half.size() == 1);
  CHECK(half[0].find("parameter terms must be a whole number") != std::string::npos);
  auto zero = h.query("(error @NAME@ zero)");
  REQUIRE(zero.size() == 1);
  CHECK(zero[0].find("parameter terms must be a number > 0") != std::string::npos);
}

TEST_CASE("A misspelt or mistyped parameter is an error naming the key, the type and the value") {
  Harness h(kScenario, {@NAME_UPPER@_PLUGIN});
  CHECK(h.startError("(@NAME@){ trems=10 }")
            .find("unknown parameter trems=10; did you mean terms?") != std::string::npos);
  CHECK(h.startError("(@NAME@){ terms=[10] }") ==
        "@NAME@: parameter terms must be a number, got [10] (an array)");
}

TEST_CASE("A hot reload stops the worker and rebuilds @NAME@ from its file for the same fact") {
  Harness h("kernel: { rate_hz: 100, worker_wait: 0.05 }\n", {@NAME_UPPER@_PLUGIN});
  h.fact(kEndless);
  h.tick();
  REQUIRE(h.isTrue("(running @NAME@)"));
  REQUIRE(h.reload("@NAME@"));  // what rebuilding the plugin while a scenario runs does
  CHECK(h.isTrue("(running @NAME@)"));
  CHECK(anyLineContains(h.log(), "@NAME@: stopped before the end"));  // the old worker
  h.fact("(@NAME@)!");
  h.tick();
}
