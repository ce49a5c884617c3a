// Two `relact run` processes share facts over Cyclone DDS on the loopback interface
// (docs/sharing.md): configs/sharing's perception and planner kernels complete one task, and a
// killed kernel's facts go from the others after its lease while they go on.
#include <doctest/doctest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "LoopbackCyclone.h"
#include "Subprocess.h"

namespace fs = std::filesystem;
using relact::test::readFile;
using relact::test::Subprocess;
using relact::test::waitForText;

namespace {

const std::string kConfigs = std::string(SOURCE_DIR) + "/configs/sharing/";

struct Run {
  std::string out;     ///< the --out folder
  std::string events;  ///< its --events file
};

Run runFolder(const std::string& name) {
  std::string dir = relact::test::temporaryFolder(name);
  return {dir, dir + "/events.jsonl"};
}

Subprocess start(const std::string& scenario, const Run& run) {
  relact::test::useLoopbackCyclone();
  return Subprocess({RELACT_BINARY, "run", scenario, "--quiet", "--out", run.out, "--events",
                     run.events});
}

std::string added(const std::string& fact) {
  return "\"op\": \"add\", \"fact\": \"" + fact;
}

std::string removed(const std::string& fact) {
  return "\"op\": \"del\", \"fact\": \"" + fact;
}

}  // namespace

TEST_CASE("the perception kernel's facts let the planner kernel's arm reach the object") {
  Run perceptionRun = runFolder("perception"), plannerRun = runFolder("planner");
  Subprocess perception = start(kConfigs + "perception.yaml", perceptionRun);
  Subprocess planner = start(kConfigs + "planner.yaml", plannerRun);
  relact::test::ProcessResult planned = planner.wait(40);
  relact::test::ProcessResult perceived = perception.wait(10);
  INFO("planner: " << planned.err);
  INFO("perception: " << perceived.err);
  CHECK(planned.exitCode == 0);
  CHECK(perceived.exitCode == 0);  // its goal is the planner's (reached objA)
  std::string events = readFile(plannerRun.events);
  CHECK(events.find(added("(pose objA){ pos=[")) != std::string::npos);
  CHECK(events.find(added("(on objA table)")) != std::string::npos);
  CHECK(events.find(added("(conv Control pos endeff objA)")) != std::string::npos);
  // Facts the perception kernel does not publish stay there.
  CHECK(events.find("(object objA)") == std::string::npos);
  CHECK(events.find("ObjectDetector") == std::string::npos);
  CHECK(readFile(perceptionRun.events).find(added("(reached objA)")) != std::string::npos);
}

TEST_CASE("a killed kernel's facts go after its lease and the other kernel goes on") {
  Run listenerRun = runFolder("listener"), firstRun = runFolder("perception1"),
      secondRun = runFolder("perception2");
  Subprocess listener = start(std::string(TEST_DATA_DIR) + "/listener.yaml", listenerRun);
  {
    Subprocess perception = start(kConfigs + "perception.yaml", firstRun);
    REQUIRE(waitForText(listenerRun.events, added("(seen objA)"), 20));
    perception.signal(SIGKILL);  // no goodbye: only the lease tells
    perception.wait(5);
  }
  // Lease 2 s; the listener has nothing else to learn it from.
  REQUIRE(waitForText(listenerRun.events, removed("(on objA table)"), 15));
  CHECK(waitForText(listenerRun.events, removed("(pose objA)"), 1));
  CHECK(waitForText(listenerRun.events, added("(lost objA)"), 1));
  REQUIRE(listener.running());
  Subprocess again = start(kConfigs + "perception.yaml", secondRun);
  relact::test::ProcessResult result = listener.wait(20);
  INFO(result.err);
  CHECK(result.exitCode == 0);  // goal (seen again objA)
  again.signal(SIGKILL);
}

TEST_CASE("relact shell's state names the kernel a shared fact came from") {
  Run perceptionRun = runFolder("perception"), shellRun = runFolder("shell");
  Subprocess perception = start(kConfigs + "perception.yaml", perceptionRun);
  std::string input = shellRun.out + "/input.txt";
  std::ofstream(input) << "wait (on objA table) 20\nstate\nquit\n";
  std::string command = std::string(RELACT_BINARY) + " shell " + TEST_DATA_DIR +
                        "/listener.yaml < " + input;
  relact::test::ProcessResult shell = Subprocess({"/bin/sh", "-c", command}).wait(30);
  perception.signal(SIGKILL);
  INFO(shell.out << shell.err);
  CHECK(shell.exitCode == 0);
  CHECK(shell.out.find("\n(on objA table)    # from perception\n") != std::string::npos);
  CHECK(shell.out.find("\n(seen objA)\n") != std::string::npos);  // the listener's own
}
