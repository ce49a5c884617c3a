// Every fault a buggy plugin can have, in process and in a relact-worker: the fault becomes an
// error fact, a bystander Timer still converges, and the event log and the final state agree.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>
#include <relact/testing/Harness.h>

#include <algorithm>
#include <chrono>
#include <thread>
#include <set>
#include <string>
#include <vector>

using relact::testing::Harness;

namespace {

std::string scenario(bool isolated, const std::string& kernelExtra = "") {
  std::string timeout = kernelExtra.find("step_timeout") == std::string::npos ? ", step_timeout: 0.3" : "";
  std::string yaml = "kernel: { rate_hz: 100" + timeout + kernelExtra + " }\n";
  if (isolated) yaml += "plugins: { isolate: [Faulty, FaultyWorker] }\n";
  return yaml;
}

Harness harness(bool isolated, const std::string& kernelExtra = "") {
  return Harness(scenario(isolated, kernelExtra), {FAULTY_PLUGIN, TIMER_PLUGIN});
}

/// The facts the timeline's + and - lines leave, sorted as facts() sorts them.
std::vector<std::string> replayed(const std::vector<std::string>& timeline) {
  std::set<std::string> facts;
  for (const std::string& line : timeline) {
    std::string fact = line.substr(2);
    if (line[0] == '+')
      facts.insert(fact);
    else
      facts.erase(fact);
  }
  return {facts.begin(), facts.end()};
}

std::string stateFact(Harness& h, const std::string& pattern) {
  auto found = h.query(pattern);
  return found.empty() ? std::string() : found.front();
}

bool logHas(const Harness& h, const std::string& text) {
  for (const std::string& line : h.log())
    if (line.find(text) != std::string::npos) return true;
  return false;
}

/// Adds the faulty fact next to a bystander Timer; returns the error fact it became.
std::string faultToFact(Harness& h, const std::string& faulty) {
  h.fact("(Timer){ duration=0.2 }");
  h.fact(faulty);
  h.tick(2);  // the fault happens in the first tick's step; the fact is there within two
  std::string error = stateFact(h, "(error Faulty f)");
  if (error.empty()) error = stateFact(h, "(error FaultyWorker f)");
  CHECK(h.runUntil("(conv Timer)", 1.0));
  CHECK(h.facts() == replayed(h.timeline()));
  CHECK_FALSE(h.isTrue("(stepped_after_failure f)"));
  return error;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("Exceptions become error facts with their message, in process and isolated") {
  for (bool isolated : {false, true}) {
    for (const char* where : {"configure", "step"}) {
      CAPTURE(isolated);
      CAPTURE(where);
      Harness h = harness(isolated);
      std::string e = faultToFact(h, std::string("(Faulty f){ fault=\"throw_std\" in=\"") + where + "\" }");
      CHECK(has(e, std::string("msg=\"Faulty: std::runtime_error in ") + where));
      CHECK_FALSE(has(e, "signal="));
      Harness other = harness(isolated);
      e = faultToFact(other, std::string("(Faulty f){ fault=\"throw_other\" in=\"") + where + "\" }");
      CHECK(has(e, "msg=\"unknown exception\""));
    }
  }
}

TEST_CASE("An exception in the interrupt handler is an error fact; the others abort") {
  for (bool isolated : {false, true}) {
    CAPTURE(isolated);
    Harness h = harness(isolated);
    h.fact("(Faulty f){ fault=\"throw_std\" in=\"interrupt\" }");
    h.fact("(Faulty g)");
    h.tick(2);
    h.interrupt();
    h.tick();
    CHECK(has(stateFact(h, "(error Faulty f)"), "in interrupt"));
    CHECK(h.isTrue("(abort Faulty g)"));
    CHECK(h.facts() == replayed(h.timeline()));
  }
}

TEST_CASE("An exception in the destructor is logged; the activity is gone and the kernel goes on") {
  for (bool isolated : {false, true}) {
    CAPTURE(isolated);
    Harness h = harness(isolated);
    h.fact("(Faulty f){ fault=\"throw_std\" in=\"destructor\" }");
    h.tick(2);
    h.fact("(Faulty f)!");
    h.tick();
    CHECK(h.query("(_ Faulty f)").empty());
    CHECK(logHas(h, "destructor threw: Faulty: std::runtime_error in destructor"));
    h.fact("(Timer){ duration=0.1 }");
    CHECK(h.runUntil("(conv Timer)", 1.0));
  }
}

TEST_CASE("An exception on a worker thread fails the activity: it is stepped no more") {
  for (bool isolated : {false, true}) {
    for (const char* fault : {"throw_std", "throw_other"}) {
      CAPTURE(isolated);
      CAPTURE(fault);
      Harness h = harness(isolated);
      std::string e = faultToFact(h, std::string("(FaultyWorker f){ fault=\"") + fault + "\" }");
      CHECK(!e.empty());
      h.tick(5);
      CHECK_FALSE(h.isTrue("(stepped_after_failure f)"));
      CHECK(logHas(h, "worker thread failed"));
    }
  }
}

TEST_CASE("An interrupt that arrives while the worker finishes leaves abort, not conv") {
  for (bool isolated : {false, true}) {
    CAPTURE(isolated);
    Harness h = harness(isolated, ", worker_wait: 0.05");
    h.fact("(FaultyWorker f){ fault=\"finish_late\" }");
    h.tick(3);
    h.interrupt();
    // The worker is past its lockstep wait (worker_wait), so it runs beside the ticks: give it
    // wall time.
    for (int i = 0; i < 2000 && !h.isTrue("(finish_refused f)"); ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      h.tick();
    }
    CHECK(h.isTrue("(finish_refused f)"));
    h.tick(2);
    CHECK(h.isTrue("(abort FaultyWorker f)"));
    CHECK_FALSE(h.isTrue("(conv FaultyWorker f)"));
  }
}

TEST_CASE("Isolated: every fatal signal, abort and exit become (error X){ signal=... }") {
  const std::vector<std::pair<std::string, std::string>> faults = {
      {"segv", "SIGSEGV"}, {"abort", "SIGABRT"}, {"fpe", "SIGFPE"},
      {"trap", "SIGILL"},  {"bus", "SIGBUS"},    {"exit", "exit"}};
  for (const auto& [fault, signal] : faults) {
    CAPTURE(fault);
    Harness h = harness(true);
    std::string e = faultToFact(h, "(Faulty f){ fault=\"" + fault + "\" }");
    CAPTURE(e);
    CHECK(has(e, "signal=\"" + signal + "\""));
    CHECK(has(e, fault == "exit" ? "exited with status 3 in step" : "died of " + signal));
    // A new fact for the type starts a fresh worker process.
    h.fact("(Faulty f)!");
    h.fact("(Faulty g)");
    h.tick(3);
    CHECK(h.isTrue("(running Faulty g)"));
  }
}

TEST_CASE("Isolated: a crash in configure, the interrupt handler or the destructor") {
  {
    Harness h = harness(true);
    CHECK(has(faultToFact(h, "(Faulty f){ fault=\"segv\" in=\"configure\" }"),
              "signal=\"SIGSEGV\""));
  }
  {
    Harness h = harness(true);
    h.fact("(Faulty f){ fault=\"abort\" in=\"interrupt\" }");
    h.fact("(Timer){ duration=0.3 }");
    h.tick(2);
    h.interrupt();
    h.tick();
    CHECK(has(stateFact(h, "(error Faulty f)"), "signal=\"SIGABRT\""));
    CHECK(h.isTrue("(abort Timer)"));
  }
  {
    Harness h = harness(true);
    h.fact("(Faulty f){ fault=\"segv\" in=\"destructor\" }");
    h.tick(2);
    h.fact("(Faulty f)!");
    h.tick();
    CHECK(h.query("(_ Faulty f)").empty());
    CHECK(logHas(h, "died of SIGSEGV"));
    h.fact("(Faulty g)");
    h.tick(2);
    CHECK(h.isTrue("(running Faulty g)"));
  }
}

TEST_CASE("Isolated: every instance of a crashed worker process gets its error fact") {
  Harness h = harness(true);
  h.fact("(Faulty g)");
  h.fact("(Faulty f){ fault=\"segv\" after=2 }");
  h.fact("(Timer){ duration=0.2 }");
  h.tick(5);
  CHECK(has(stateFact(h, "(error Faulty f)"), "signal=\"SIGSEGV\""));
  std::string other = stateFact(h, "(error Faulty g)");
  CHECK(has(other, "signal=\"SIGSEGV\""));
  CHECK(has(other, "shares its worker process"));
  CHECK(h.runUntil("(conv Timer)", 1.0));
}

TEST_CASE("Isolated: a crash on a worker thread") {
  Harness h = harness(true);
  std::string e = faultToFact(h, "(FaultyWorker f){ fault=\"segv\" }");
  CHECK(has(e, "signal=\"SIGSEGV\""));
}

TEST_CASE("Isolated: a step that never returns is killed after kernel.step_timeout") {
  Harness h = harness(true);
  std::string e = faultToFact(h, "(Faulty f){ fault=\"loop\" }");
  CAPTURE(e);
  CHECK(has(e, "signal=\"SIGKILL\""));
  CHECK(has(e, "msg=\"step did not return within 0.3 s\""));
}

TEST_CASE("Isolated: a worker process over kernel.worker_memory_mb is killed") {
  Harness h = harness(true, ", worker_memory_mb: 300, step_timeout: 30");
  // (30 s: the allocation must be what ends the step, not the clock)
  std::string e = faultToFact(h, "(Faulty f){ fault=\"alloc\" }");
  CAPTURE(e);
  CHECK(has(e, "signal=\"SIGKILL\""));
  CHECK(has(e, "over kernel.worker_memory_mb = 300"));
}

TEST_CASE("Isolated: a worker thread that never stops goes with its process") {
  Harness h = harness(true, ", worker_wait: 0.05");
  h.fact("(FaultyWorker f){ fault=\"never_stops\" }");
  h.fact("(Timer){ duration=0.2 }");
  h.tick(3);
  h.fact("(FaultyWorker f)!");
  h.tick();
  CHECK(h.query("(_ FaultyWorker f)").empty());
  CHECK(h.runUntil("(conv Timer)", 1.0));
  h.fact("(FaultyWorker g)");
  CHECK(h.runUntil("(conv FaultyWorker g)", 1.0));
}

TEST_CASE("In process: a worker thread that never stops is kept, and the kernel goes on") {
  Harness h = harness(false, ", worker_wait: 0.05");
  h.fact("(FaultyWorker f){ fault=\"never_stops\" }");
  h.fact("(Timer){ duration=0.2 }");
  h.tick(3);
  h.fact("(FaultyWorker f)!");
  h.tick();
  CHECK(h.query("(_ FaultyWorker f)").empty());
  CHECK(logHas(h, "did not stop"));
  CHECK(h.runUntil("(conv Timer)", 1.0));
}

TEST_CASE("A step over kernel.step_budget is logged with the activity's name and duration") {
  for (bool isolated : {false, true}) {
    CAPTURE(isolated);
    Harness h = harness(isolated, ", step_budget: 0.005");
    h.fact("(Faulty f){ fault=\"slow\" }");
    h.tick(3);
    CHECK(h.isTrue("(running Faulty f)"));
    bool logged = false;
    for (const std::string& line : h.log())
      logged = logged || (has(line, "(Faulty f)") && has(line, "activitySpinnerStep took") &&
                          has(line, "over kernel.step_budget (5.0 ms)"));
    CHECK(logged);
  }
}

TEST_CASE("Isolated activities see the same SDK: facts, queries, time, interrupts") {
  Harness h = harness(true);
  h.fact("(Faulty f)");
  h.fact("(Timer){ duration=0.1 }");
  h.tick(3);
  CHECK(h.isTrue("(running Faulty f)"));
  h.interrupt();
  h.tick();
  CHECK(h.isTrue("(abort Faulty f)"));
  CHECK(h.isTrue("(abort Timer)"));
}

TEST_CASE("The fast path on or off (kernel.worker_spin_us): the same steps, faults and facts") {
  // Three worker processes (more than this machine may have CPUs to busy-wait on), several
  // instances each, a crash among them: the outcome must not depend on how the sides wait.
  std::vector<std::vector<std::string>> outcomes;
  for (const char* spin : {"0", "50", "500"}) {
    CAPTURE(spin);
    Harness h(std::string("kernel: { rate_hz: 100, step_timeout: 0.3, worker_spin_us: ") + spin +
                  " }\nplugins: { isolate: [Faulty, FaultyWorker, Timer] }\n",
              {FAULTY_PLUGIN, TIMER_PLUGIN});
    h.fact("(Faulty a)");
    h.fact("(Faulty f){ fault=\"segv\" after=4 }");
    h.fact("(Faulty b)");
    h.fact("(FaultyWorker w)");
    h.fact("(Timer t1){ duration=0.1 }");
    h.fact("(Timer t2){ duration=0.2 }");
    CHECK(h.runUntil("(conv Timer t2)", 2.0));
    CHECK(has(stateFact(h, "(error Faulty f)"), "signal=\"SIGSEGV\""));
    CHECK(has(stateFact(h, "(error Faulty b)"), "shares its worker process"));
    CHECK(h.isTrue("(conv FaultyWorker w)"));
    CHECK(h.isTrue("(conv Timer t1)"));
    CHECK(h.facts() == replayed(h.timeline()));
    outcomes.push_back(h.facts());
  }
  CHECK(outcomes[0] == outcomes[1]);
  CHECK(outcomes[0] == outcomes[2]);
}

TEST_CASE("kernel.worker_spin_us out of range is refused with the key's name") {
  try {
    Harness h("kernel: { worker_spin_us: -5 }\n", {TIMER_PLUGIN});
    FAIL("no error");
  } catch (const std::exception& e) {
    CHECK(has(e.what(), "kernel.worker_spin_us must be in [0, 10000], not '-5'"));
  }
}
