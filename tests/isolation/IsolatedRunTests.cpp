// `relact run` with isolated activities end to end: the example of docs/isolation.md, and the
// --isolate and --isolate-all flags.
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "Subprocess.h"

namespace fs = std::filesystem;
using relact::test::scratchDir;
using relact::test::readFile;
using relact::test::runRelact;

TEST_CASE("docs/isolation.md: its example scenario is the file it names, and it reaches its goal") {
  const std::string example = std::string(SOURCE_DIR) + "/configs/examples/isolated.yaml";
  CHECK(readFile(std::string(SOURCE_DIR) + "/docs/isolation.md").find(readFile(example)) !=
        std::string::npos);
  fs::path dir = scratchDir("isolated-example");
  auto r = runRelact({"run", example, "--quiet", "--final-state", (dir / "final.txt").string()});
  INFO(r.err);
  CHECK(r.exitCode == 0);
  CHECK(readFile((dir / "final.txt").string()).find("(conv Timer long)") != std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("relact run --isolate TYPE: a crash in that type is a fact, the run goes on to its goal") {
  fs::path dir = scratchDir("isolate-flag");
  fs::path scenario = dir / "crash.yaml";
  std::ofstream(scenario) << "facts: ['(Faulty f){ fault=\"segv\" after=2 }', '(Timer){ duration=0.2 }']\n"
                             "goal: '(conv Timer)'\n";
  const std::string plugins = fs::path(FAULTY_PLUGIN).parent_path().string();
  fs::path events = dir / "events.jsonl";
  auto r = runRelact({"run", scenario.string(), "--plugin-path", plugins, "--isolate", "Faulty",
                      "--quiet", "--events", events.string(), "--final-state",
                      (dir / "final.txt").string()});
  INFO(r.err);
  CHECK(r.exitCode == 0);
  std::string state = readFile((dir / "final.txt").string());
  CHECK(state.find("(error Faulty f){ msg=\"the worker process died of SIGSEGV (Segmentation "
                   "fault) in step\" signal=\"SIGSEGV\" }") != std::string::npos);
  CHECK(readFile(events.string()).find("(error Faulty f)") != std::string::npos);
  // In process the same scenario would end the run with the kernel (exit 139).
  auto all = runRelact({"run", scenario.string(), "--plugin-path", plugins, "--isolate-all",
                        "--quiet"});
  CHECK(all.exitCode == 0);
  fs::remove_all(dir);
}

TEST_CASE("Lockstep stays deterministic: the obstacle variant's event log is the same isolated") {
  fs::path dir = scratchDir("isolated-determinism");
  const std::string scenario = std::string(SOURCE_DIR) + "/configs/experiment/obstacle.yaml";
  std::string logs[2];
  for (int isolated = 0; isolated < 2; ++isolated) {
    fs::path out = dir / (isolated ? "isolated" : "in-process");
    fs::create_directories(out);
    std::vector<std::string> args = {"run", scenario, "--out", out.string(), "--events",
                                     (out / "events.jsonl").string(), "--quiet"};
    if (isolated) args.push_back("--isolate-all");
    auto r = runRelact(args);
    INFO(r.err);
    CHECK(r.exitCode == 0);
    logs[isolated] = readFile((out / "events.jsonl").string());
  }
  CHECK(logs[0].find("(moveerr runTrajectory)") != std::string::npos);
  CHECK(logs[0] == logs[1]);
  fs::remove_all(dir);
}
