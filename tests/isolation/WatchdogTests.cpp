// A step that never returns in the kernel's own process: the second Ctrl+C within 2 s still
// writes the final state, flushes the events and exits 130 (the watchdog thread does it).
#include <doctest/doctest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "Subprocess.h"

namespace fs = std::filesystem;
using relact::test::readFile;
using relact::test::Subprocess;
using relact::test::waitForText;

#ifdef __SANITIZE_THREAD__
// ThreadSanitizer delivers an asynchronous signal only when the receiving thread next enters the
// C library, which a step spinning in plain code never does: the kernel never hears the Ctrl+C.
constexpr bool kSignalsReachASpinningThread = false;
#else
constexpr bool kSignalsReachASpinningThread = true;
#endif

TEST_CASE("A hung step does not block Ctrl+C: the second one writes the final state, exits 130" *
          doctest::skip(!kSignalsReachASpinningThread)) {
  fs::path dir = relact::test::scratchDir("watchdog");
  fs::path scenario = dir / "hang.yaml";
  std::ofstream(scenario) << "kernel: { rate_hz: 100, timeout: 60 }\n"
                             "facts: ['(Timer){ duration=0.05 }', '(Faulty f){ fault=\"loop\" after=20 }']\n";
  fs::path events = dir / "events.jsonl";
  fs::path finalState = dir / "final.txt";
  Subprocess run({RELACT_BINARY, "run", scenario.string(), "--plugin-path",
                  fs::path(FAULTY_PLUGIN).parent_path().string(), "--events", events.string(),
                  "--final-state", finalState.string(), "--no-watch", "--quiet"});
  REQUIRE(waitForText(events.string(), "(conv Timer)", 30));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // now inside the endless step
  run.signal(SIGINT);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  run.signal(SIGINT);
  relact::test::ProcessResult r = run.wait(20);
  CHECK(r.exitCode == 130);
  CHECK(r.err.find("activitySpinnerStep of (Faulty f) has not returned") != std::string::npos);
  std::string state = readFile(finalState.string());
  CHECK(state.find("(conv Timer)") != std::string::npos);
  CHECK(state.find("(running Faulty f)") != std::string::npos);
  std::string log = readFile(events.string());
  CHECK(log.find("\"fact\": \"(running Faulty f)\"") != std::string::npos);
  fs::remove_all(dir);
}
