// A fatal signal in an in-process activity's code: the run still ends with its final state and
// events, the activity's error fact, and a line saying which type to isolate (docs/isolation.md).
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "Subprocess.h"

namespace fs = std::filesystem;
using relact::test::readFile;
using relact::test::runRelact;

TEST_CASE("In process: a segfault, abort or SIGFPE in a step writes the final state and events") {
  struct Case {
    const char* fault;
    const char* signal;
    int exitCode;
  };
  for (Case c :
       {Case{"segv", "SIGSEGV", 139}, Case{"abort", "SIGABRT", 134}, Case{"fpe", "SIGFPE", 136}}) {
    CAPTURE(c.fault);
    fs::path dir = fs::temp_directory_path() /
                   ("relact-fatal-" + std::string(c.fault) + "-" + std::to_string(getpid()));
    fs::create_directories(dir);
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
