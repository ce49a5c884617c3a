// The lifecycle of SPEC §4 and the exception barrier, through a real kernel.
#include <doctest/doctest.h>
#include <relact/testing/Harness.h>

#include <algorithm>

using relact::testing::Harness;

namespace {

const char* kScenario = "kernel: { rate_hz: 100 }\n";

bool contains(const std::vector<std::string>& lines, const std::string& part) {
  return std::any_of(lines.begin(), lines.end(),
                     [&](const std::string& l) { return l.find(part) != std::string::npos; });
}

std::string only(const std::vector<std::string>& facts) {
  REQUIRE(facts.size() == 1);
  return facts.front();
}

int steps(Harness& h, const std::string& counter) {
  auto facts = h.query("(steps Counter " + counter + ")");
  if (facts.empty()) return 0;
  auto pos = facts[0].find("n=");
  return std::stoi(facts[0].substr(pos + 2));
}

}  // namespace

TEST_CASE("an activity fact starts an instance; its state fact follows; removal destroys it") {
  Harness h(kScenario, {TEST_ACTIVITIES});
  h.fact("(Counter c)");
  h.tick();
  CHECK(h.isTrue("(running Counter c)"));
  CHECK(steps(h, "c") == 1);  // started and stepped in the same tick
  h.tick(4);
  CHECK(steps(h, "c") == 5);
  h.fact("(Counter c)!");
  h.tick();
  CHECK_FALSE(h.isTrue("(running Counter c)"));
  int before = steps(h, "c");
  h.tick(3);
  CHECK(steps(h, "c") == before);  // no longer stepped
  const auto& t = h.timeline();
  auto at = [&](const std::string& line) { return std::find(t.begin(), t.end(), line) - t.begin(); };
  CHECK(at("+ (configure Counter c)") < at("+ (running Counter c)"));
  CHECK(at("- (configure Counter c)") < at("+ (running Counter c)"));
  CHECK(at("- (Counter c)") < at("- (running Counter c)"));
}

TEST_CASE("a user state is shown as s<N>") {
  Harness h(kScenario, {TEST_ACTIVITIES});
  h.fact("(UserState)");
  h.tick();
  CHECK(h.isTrue("(s243 UserState)"));
  CHECK_FALSE(h.isTrue("(running UserState)"));
  h.fact("(UserState x){ state=7 }");
  h.tick();
  CHECK(h.isTrue("(s7 UserState x)"));
}

TEST_CASE("an exception from each method gives its state and message; others keep stepping") {
  struct Case {
    const char* fact;
    const char* state;
    const char* message;
  };
  const Case cases[] = {
      {"(Thrower){ throw_in=\"configure\" }", "error", "thrown from configure"},
      {"(Thrower){ throw_in=\"configure\" kind=\"file\" }", "fileerr", "thrown from configure"},
      {"(Thrower){ throw_in=\"step\" kind=\"move\" }", "moveerr", "thrown from step"},
      {"(Thrower){ throw_in=\"step\" kind=\"std\" }", "error", "thrown from step"},
      {"(Thrower){ throw_in=\"step\" kind=\"int\" }", "error", "unknown exception"},
      {"(ThrowInConstructor)", "error", "thrown from the constructor"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.fact);
    Harness h(kScenario, {TEST_ACTIVITIES});
    h.fact("(Counter bystander)");
    h.fact(c.fact);
    h.tick(3);
    std::string name = std::string(c.fact).find("Constructor") != std::string::npos
                           ? "ThrowInConstructor" : "Thrower";
    std::string stateFact = only(h.query(std::string("(") + c.state + " " + name + ")"));
    CHECK(stateFact.find(c.message) != std::string::npos);
    CHECK(h.query("(running " + name + ")").empty());
    CHECK(steps(h, "bystander") == 3);
    CHECK(h.isTrue("(running Counter bystander)"));
  }
}

TEST_CASE("an exception from the interrupt handler and the destructor is caught") {
  Harness h(kScenario, {TEST_ACTIVITIES});
  h.fact("(Counter bystander)");
  h.fact("(Thrower){ throw_in=\"interrupt\" }");
  h.tick();
  h.interrupt();
  h.tick();
  CHECK(only(h.query("(error Thrower)")).find("thrown from interrupt") != std::string::npos);
  CHECK(h.isTrue("(abort Counter bystander)"));

  h.fact("(Thrower d){ throw_in=\"destructor\" }");
  h.tick();
  h.fact("(Thrower d)!");
  h.tick(2);
  CHECK_FALSE(h.isTrue("(running Thrower d)"));
  CHECK(contains(h.log(), "destructor threw: thrown from the destructor"));
  CHECK(steps(h, "bystander") == 5);
}

TEST_CASE("a threaded activity works off the spinner; its exceptions become state facts") {
  Harness h(kScenario, {TEST_ACTIVITIES});
  h.fact("(Worker){ work=0.02 }");
  CHECK(h.runUntil("(conv Worker)", 1.0));
  CHECK(h.isTrue("(result Worker)"));

  h.fact("(Worker bad){ kind=\"file\" }");
  CHECK(h.runUntil("(fileerr Worker bad)", 1.0));
  CHECK(only(h.query("(fileerr Worker bad)")).find("worker: specs missing") != std::string::npos);
  h.fact("(Worker std){ kind=\"std\" }");
  CHECK(h.runUntil("(error Worker std)", 1.0));
}

TEST_CASE("an interrupt aborts a running worker, which stops; the kernel keeps ticking") {
  Harness h("kernel: { rate_hz: 100, worker_wait: 0 }\n", {TEST_ACTIVITIES});
  h.fact("(Forever)");
  h.fact("(Counter c)");
  h.tick(2);
  REQUIRE(h.isTrue("(running Forever)"));
  h.interrupt();
  h.tick();
  CHECK(h.isTrue("(abort Forever)"));
  CHECK(h.isTrue("(abort Counter c)"));
  int before = steps(h, "c");
  h.tick(5);
  CHECK(steps(h, "c") == before + 5);
  h.fact("(Forever)!");
  h.tick();
  CHECK_FALSE(h.isTrue("(abort Forever)"));
}

TEST_CASE("lockstep time stands still while a worker computes") {
  Harness h(kScenario, {TEST_ACTIVITIES});
  h.fact("(Worker){ work=0.2 }");
  REQUIRE(h.runUntil("(conv Worker)", 5.0));
  CHECK(h.time() < 0.05);
}

TEST_CASE("a worker that does not stop is reported and its library is kept, not crashed") {
  Harness h("kernel: { rate_hz: 100, clock: realtime }\n", {TEST_ACTIVITIES});
  h.fact("(Forever){ hang=3 }");
  h.tick();
  h.fact("(Forever)!");
  h.tick();
  CHECK(contains(h.log(), "did not stop"));
  CHECK_FALSE(h.isTrue("(running Forever)"));
}
