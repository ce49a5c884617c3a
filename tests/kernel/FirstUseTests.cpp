// What a first-time user runs into (issue 18): the run's timeline filter, warnings about facts
// that start nothing and plugin folders one level too high, and the wording of messages.
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "Subprocess.h"

using namespace relact::test;
namespace fs = std::filesystem;

namespace {
std::string data(const char* name) {
  return std::string(TEST_DATA_DIR) + "/" + name;
}

/// A scenario file with `text`, in a fresh folder that is removed with it.
struct TempScenario {
  fs::path dir;
  std::string file;
  explicit TempScenario(const std::string& text) {
    static int counter = 0;
    dir = fs::temp_directory_path() /
          ("relact-first-use-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
    fs::create_directories(dir);
    file = (dir / "scenario.yaml").string();
    std::ofstream(file) << text;
  }
  ~TempScenario() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
};

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}
}  // namespace

TEST_CASE("run --hide PATTERN (repeatable) leaves changes out of the timeline; --show keeps some") {
  ProcessResult all = runRelact({"run", data("timer_goal.yaml")});
  REQUIRE(all.exitCode == 0);
  CHECK(contains(all.out, "+ (running Timer)"));
  ProcessResult hidden =
      runRelact({"run", data("timer_goal.yaml"), "--hide", "(running Timer _)", "--hide",
                 "configure Timer _", "--hide", "(running Timer)", "--hide", "configure Timer"});
  CHECK(hidden.exitCode == 0);
  CHECK_FALSE(contains(hidden.out, "(running Timer"));
  CHECK_FALSE(contains(hidden.out, "(configure Timer"));
  CHECK(contains(hidden.out, "+ (conv Timer second)"));
  ProcessResult shown = runRelact({"run", data("timer_goal.yaml"), "--hide", "(conv Timer)",
                                   "--hide", "(conv Timer _)", "--show", "(conv Timer second)"});
  CHECK(shown.exitCode == 0);
  CHECK_FALSE(contains(shown.out, "+ (conv Timer)\n"));
  CHECK(contains(shown.out, "+ (conv Timer second)"));
  ProcessResult bad = runRelact({"run", data("timer_goal.yaml"), "--hide", "(conv Timer"});
  CHECK(bad.exitCode == 2);
  CHECK(contains(bad.err, "--hide"));
}

TEST_CASE("check and run warn about a fact that starts nothing and that nothing reads") {
  TempScenario s(
      "name: typo\n"
      "kernel: { rate_hz: 100, timeout: 0.2 }\n"
      "facts: ['(Timr first){ duration=0.1 }', '(Blink)', '(Ready)', '(on a b)', '(timer x)']\n"
      "rules:\n"
      "  - { name: go, if: ['(Ready)'], then: ['(Timer second){ duration=0.1 }'] }\n"
      "goal: '(conv Timr first)'\n");
  ProcessResult check = runRelact({"check", s.file});
  CHECK(check.exitCode == 0);
  CHECK(contains(check.out, "valid"));
  CHECK(contains(check.err, "warning: " + s.file + ": (Blink) starts no activity"));
  CHECK(contains(check.err,
                 "(timer x) starts no activity: no activity type 'timer' is loaded "
                 "(did you mean Timer?)"));
  CHECK_FALSE(contains(check.err, "(Ready)"));   // a rule reads it
  CHECK_FALSE(contains(check.err, "(on a b)"));  // an ordinary fact
  // The goal reads (Timr first)'s state, not the fact: it is still a typo for Timer.
  CHECK(contains(check.err,
                 "(Timr first) starts no activity: no activity type 'Timr' is loaded "
                 "(did you mean Timer?)"));
  ProcessResult run = runRelact({"run", s.file, "--quiet"});
  CHECK(run.exitCode == 1);
  CHECK(contains(run.err, "(did you mean Timer?)"));
}

TEST_CASE("a plugin folder that holds no plugin but has one below it is warned about") {
  const std::string top = TEST_PLUGIN_DIR;
  ProcessResult r = runRelact({"check", data("timer_goal.yaml"), "--plugin-path", top});
  CHECK(r.exitCode == 0);
  CHECK(contains(r.err, "warning: plugin folder " + top + " holds no plugin, but " + top + "/"));
  CHECK(contains(r.err, "did you mean --plugin-path " + top + "/"));
  ProcessResult good =
      runRelact({"check", data("timer_goal.yaml"), "--plugin-path", top + "/good"});
  CHECK(good.exitCode == 0);
  CHECK_FALSE(contains(good.err, "holds no plugin"));
}

TEST_CASE("messages read as sentences: a missing folder, the timeout") {
  ProcessResult missing = runRelact({"check", data("timer_goal.yaml"), "--plugin-path", "nowhere"});
  CHECK(missing.exitCode == 2);
  CHECK(contains(missing.err, "plugin folder nowhere does not exist"));
  ProcessResult timeout = runRelact({"run", data("timer_timeout.yaml"), "--quiet"});
  CHECK(timeout.exitCode == 1);
  CHECK(contains(timeout.err, "timeout: no goal after 0.5 s (t = 0.500 s)"));
}

TEST_CASE("the README's events line is what the events file holds") {
  const std::string readme = readFile(std::string(SOURCE_DIR) + "/README.md");
  const auto start = readme.find("{\"t\": ");
  REQUIRE(start != std::string::npos);
  const std::string line = readme.substr(start, readme.find('}', start) + 1 - start);
  TempScenario out("");
  const std::string events = (out.dir / "events.jsonl").string();
  ProcessResult r = runRelact({"run", std::string(SOURCE_DIR) + "/configs/examples/timers.yaml",
                               "--events", events, "--quiet"});
  CHECK(r.exitCode == 0);
  CAPTURE(line);
  CHECK(contains(readFile(events), line + "\n"));
}

TEST_CASE("check configures the initial activities: a misspelt or mistyped parameter is invalid") {
  TempScenario s(
      "name: typo\nfacts: ['(Timer first){ duraton=0.5 }', '(Timer ok){ duration=1 }']\n");
  ProcessResult check = runRelact({"check", s.file});
  CHECK(check.exitCode == 2);
  CHECK(contains(check.err, s.file + ": an initial activity does not start: (error Timer first){ "
                                     "msg=\"Timer: unknown parameter duraton=0.5; did you mean "
                                     "duration?"));
  CHECK_FALSE(contains(check.err, "Timer ok"));
  CHECK_FALSE(contains(check.out, "valid"));
  TempScenario typed("name: typed\nfacts: ['(Timer){ duration=\"0.5\" }']\n");
  ProcessResult wrong = runRelact({"check", typed.file});
  CHECK(wrong.exitCode == 2);
  CHECK(contains(wrong.err, "parameter duration must be a number, got \\\"0.5\\\" (a string)"));
}

TEST_CASE("run makes the folders of --events and --final-state, as it does for --out") {
  TempScenario scratch("");
  const std::string events = (scratch.dir / "new" / "events.jsonl").string();
  const std::string final = (scratch.dir / "other" / "final.txt").string();
  ProcessResult r = runRelact(
      {"run", data("timer_goal.yaml"), "--events", events, "--final-state", final, "--quiet"});
  CHECK(r.exitCode == 0);
  CHECK(contains(readFile(events), "(conv Timer second)"));
  CHECK(contains(readFile(final), "(conv Timer second)"));
}
