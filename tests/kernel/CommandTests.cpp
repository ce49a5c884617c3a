// The relact command end to end: exit codes, --events, --final-state, check, plugins, SIGINT.
#include <doctest/doctest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include "Subprocess.h"

using namespace relact::test;
namespace fs = std::filesystem;

namespace {
std::string data(const char* name) { return std::string(TEST_DATA_DIR) + "/" + name; }
std::string temp(const std::string& name) {
  return (fs::temp_directory_path() / ("relact-cmd-" + std::to_string(getpid()) + "-" + name)).string();
}
const std::string kGood = std::string(TEST_PLUGIN_DIR) + "/good";
}  // namespace

TEST_CASE("run: the goal is reached through a rule; events and final state are written") {
  std::string events = temp("timer.jsonl"), final = temp("timer.final");
  ProcessResult r = runRelact({"run", data("timer_goal.yaml"), "--events", events,
                               "--final-state", final});
  CHECK(r.exitCode == 0);
  std::string log = readFile(events);
  CHECK(log.find("{\"t\": 0.000000, \"op\": \"add\", \"fact\": \"(Timer){ duration=0.5 }\"}") != std::string::npos);
  CHECK(log.find("\"op\": \"add\", \"fact\": \"(conv Timer)\"}") != std::string::npos);
  CHECK(log.find("\"op\": \"del\", \"fact\": \"(conv Timer)\"}") != std::string::npos);
  CHECK(log.find("(conv Timer second)") != std::string::npos);
  CHECK(log.find("(conv Timer)") < log.find("(conv Timer second)"));
  CHECK(readFile(final).find("(conv Timer second)\n") != std::string::npos);
  CHECK(r.out.find("+ (conv Timer second)") != std::string::npos);  // the timeline
  fs::remove(events);
  fs::remove(final);
}

TEST_CASE("run: lockstep gives the same event log every time") {
  std::string a = temp("a.jsonl"), b = temp("b.jsonl");
  CHECK(runRelact({"run", data("timer_goal.yaml"), "--events", a, "--quiet"}).exitCode == 0);
  CHECK(runRelact({"run", data("timer_goal.yaml"), "--events", b, "--quiet"}).exitCode == 0);
  CHECK(readFile(a) == readFile(b));
  CHECK_FALSE(readFile(a).empty());
}

TEST_CASE("run: a fail fact exits 1, so does a timeout") {
  ProcessResult fail = runRelact({"run", data("timer_fail.yaml"), "--quiet"});
  CHECK(fail.exitCode == 1);
  CHECK(fail.err.find("fail fact: (error Timer)") != std::string::npos);
  ProcessResult timeout = runRelact({"run", data("timer_timeout.yaml"), "--quiet"});
  CHECK(timeout.exitCode == 1);
  CHECK(timeout.err.find("timeout") != std::string::npos);
  ProcessResult shorter = runRelact({"run", data("timer_goal.yaml"), "--timeout", "0.3", "--quiet"});
  CHECK(shorter.exitCode == 1);
}

TEST_CASE("check and run: a bad scenario exits 2 naming the file and line") {
  ProcessResult r = runRelact({"check", data("unknown_key.yaml")});
  CHECK(r.exitCode == 2);
  CHECK(r.err.find("unknown_key.yaml:3:1: the scenario has an unknown key 'colour'") != std::string::npos);
  ProcessResult w = runRelact({"run", data("wrong_type.yaml")});
  CHECK(w.exitCode == 2);
  CHECK(w.err.find("wrong_type.yaml:3:") != std::string::npos);
  CHECK(runRelact({"check", data("timer_goal.yaml")}).exitCode == 0);
  CHECK(runRelact({"run"}).exitCode == 2);
  CHECK(runRelact({"run", data("timer_goal.yaml"), "--clock", "sundial"}).exitCode == 2);
}

TEST_CASE("plugins: lists the bundled types and refusals") {
  ProcessResult r = runRelact({"plugins"});
  CHECK(r.exitCode == 0);
  CHECK(r.out.find("Timer") != std::string::npos);
  ProcessResult dup = runRelact({"plugins", "--plugin-path", kGood, "--plugin-path",
                                 std::string(TEST_PLUGIN_DIR) + "/duplicate"});
  CHECK(dup.exitCode == 2);
  CHECK(dup.out.find("Counter") != std::string::npos);
  CHECK(dup.err.find("Duplicate.so: provides activity type 'Counter', already loaded") !=
        std::string::npos);
}

TEST_CASE("SIGINT aborts the activities and the kernel lives on; a second one exits 130") {
  std::string events = temp("sigint.jsonl");
  Subprocess p({RELACT_BINARY, "run", data("forever_realtime.yaml"), "--plugin-path", kGood,
                "--events", events, "--quiet"});
  REQUIRE(waitForText(events, "(running Forever)", 20));
  p.signal(SIGINT);
  CHECK(waitForText(events, "(abort Forever)", 10));
  CHECK(waitForText(events, "(abort Counter c)", 10));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  CHECK(p.running());
  p.signal(SIGINT);
  ProcessResult r = p.wait(20);
  CHECK(r.exitCode == 130);
  CHECK(r.err.find("second interrupt") != std::string::npos);
  fs::remove(events);
}

TEST_CASE("the README's first scenario runs and reaches its goal") {
  std::string readme = readFile(std::string(SOURCE_DIR) + "/README.md");
  std::string open = "```yaml first-scenario\n";
  auto begin = readme.find(open);
  REQUIRE(begin != std::string::npos);
  begin += open.size();
  auto end = readme.find("```", begin);
  REQUIRE(end != std::string::npos);
  std::string file = temp("first-scenario.yaml");
  {
    std::ofstream out(file);
    out << readme.substr(begin, end - begin);
  }
  std::string final = temp("first.final");
  ProcessResult r = runRelact({"run", file, "--quiet", "--final-state", final});
  CHECK(r.exitCode == 0);
  CHECK(readFile(final).find("(conv Timer second)") != std::string::npos);
  CHECK(readFile(std::string(SOURCE_DIR) + "/configs/examples/timers.yaml")
            .find(readme.substr(begin, end - begin)) != std::string::npos);
  fs::remove(file);
  fs::remove(final);
}
