// A fatal signal or exit() in an in-process activity's code: the run still ends with its final
// state and events, the activity's error fact, and a line saying which type to isolate
// (docs/isolation.md).
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "Subprocess.h"

namespace fs = std::filesystem;
using relact::test::readFile;
using relact::test::runRelact;

TEST_CASE("In process: a segfault, abort, SIGFPE or exit() in a step writes the final state and events") {
  struct Case {
    const char* fault;
    const char* signal;
    int exitCode;
  };
  for (Case c :
       {Case{"segv", "SIGSEGV", 139}, Case{"abort", "SIGABRT", 134}, Case{"fpe", "SIGFPE", 136},
        Case{"exit", "exit(3)", 3}}) {
    CAPTURE(c.fault);
    fs::path dir = relact::test::scratchDir("fatal-" + std::string(c.fault));
    fs::path scenario = dir / "crash.yaml";
    std::ofstream(scenario) << "facts: ['(Faulty f){ fault=\"" << c.fault
                            << "\" after=3 }', '(Timer bystander){ duration=10 }', '(noted)']\n";
    fs::path events = dir / "events.jsonl";
    fs::path final = dir / "final.txt";
    auto r = runRelact({"run", scenario.string(), "--plugin-path",
                        fs::path(FAULTY_PLUGIN).parent_path().string(), "--quiet", "--events",
                        events.string(), "--final-state", final.string()});
    INFO(r.err);
    CHECK(r.exitCode == c.exitCode);
    CHECK(r.err.find(std::string("relact: ") + c.signal) != std::string::npos);
    CHECK(r.err.find("activitySpinnerStep of (Faulty f)") != std::string::npos);
    CHECK(r.err.find("--isolate Faulty") != std::string::npos);
    std::string state = readFile(final.string());
    CHECK(state.find("(error Faulty f)") != std::string::npos);
    CHECK(state.find(std::string("{ msg=\"") + c.signal) != std::string::npos);
    CHECK(state.find("(running Timer bystander)") != std::string::npos);
    CHECK(state.find("(noted)") != std::string::npos);
    std::string log = readFile(events.string());
    CHECK(log.find("(error Faulty f)") != std::string::npos);
    CHECK(log.find("(running Timer bystander)") != std::string::npos);
    fs::remove_all(dir);
  }
}

TEST_CASE("In process: exit() in configure is the activity's error; the kernel's own exit is not") {
  fs::path dir = relact::test::scratchDir("exit");
  fs::path scenario = dir / "exit.yaml";
  std::ofstream(scenario) << "facts: ['(Timer bystander){ duration=0.05 }', '(Faulty f){ "
                             "fault=\"exit\" in=\"configure\" }']\n";
  fs::path final = dir / "final.txt";
  auto r = runRelact({"run", scenario.string(), "--plugin-path",
                      fs::path(FAULTY_PLUGIN).parent_path().string(), "--quiet",
                      "--final-state", final.string()});
  INFO(r.err);
  CHECK(r.exitCode == 3);
  CHECK(r.err.find("relact: exit(3) in configure of (Faulty f)") != std::string::npos);
  CHECK(readFile(final.string()).find("(error Faulty f){ msg=\"exit(3) in configure ended the "
                                      "kernel's process (isolate Faulty to survive it)\" }") !=
        std::string::npos);
  // A run that ends by itself exits as before, its exit handlers finding no plugin call.
  std::ofstream(scenario) << "facts: ['(Timer t){ duration=0.05 }']\ngoal: '(conv Timer t)'\n";
  r = runRelact({"run", scenario.string(), "--quiet", "--final-state", final.string()});
  CHECK(r.exitCode == 0);
  CHECK(readFile(final.string()).find("(conv Timer t)") != std::string::npos);
  fs::remove_all(dir);
}
