// relact run --record / relact replay as a user runs them: replay's facts against the run's own
// event log (--events) and final state (--final-state); a run killed mid-way; the flags.
#include <doctest/doctest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "Subprocess.h"

namespace fs = std::filesystem;
using relact::test::readFile;
using relact::test::runRelact;
using relact::test::Subprocess;

namespace {

struct Scratch {
  fs::path path;
  Scratch() {
    std::string pattern = (fs::temp_directory_path() / "relact-replay-XXXXXX").string();
    path = mkdtemp(pattern.data());
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

/// The facts of an --events log after every change stamped at or before t.
std::vector<std::string> factsFromEventLog(const std::string& file, double t) {
  std::map<std::string, std::string> holding;
  for (const std::string& line : lines(readFile(file))) {
    auto e = nlohmann::json::parse(line);
    if (e["t"].get<double>() > t + 1e-9) break;
    std::string fact = e["fact"];
    std::string tuple = fact.substr(0, fact.find(')') + 1);
    if (e["op"] == "add")
      holding[tuple] = fact;
    else
      holding.erase(tuple);
  }
  std::vector<std::string> out;
  for (const auto& [tuple, fact] : holding) out.push_back(fact);
  std::sort(out.begin(), out.end());
  return out;
}

nlohmann::json replayJson(const std::string& file, const std::string& at) {
  auto r = runRelact({"replay", file, "--at", at, "--json"});
  REQUIRE_MESSAGE(r.exitCode == 0, r.err);
  return nlohmann::json::parse(r.out);
}

}  // namespace

TEST_SUITE("record") {
  TEST_CASE("relact replay --at T: the event log's facts at T; at the end: the final state") {
    Scratch dir;
    auto run = runRelact({"run", std::string(SOURCE_DIR) + "/configs/experiment/normal.yaml",
                          "--out", dir / "out", "--events", dir / "events.jsonl",
                          "--final-state", dir / "final.txt", "--quiet", "--no-watch"});
    REQUIRE_MESSAGE(run.exitCode == 0, run.err);
    const std::string mcap = dir / "out/run.mcap";
    REQUIRE(fs::exists(mcap));  // the default with --out

    auto end = runRelact({"replay", mcap});
    REQUIRE(end.exitCode == 0);
    std::vector<std::string> printed;
    for (const std::string& l : lines(end.out))
      if (l[0] == '(') printed.push_back(l);
    CHECK(printed == lines(readFile(dir / "final.txt")));
    CHECK(end.out.find("# joints at t = 4.010 s") != std::string::npos);
    CHECK(end.out.find("joint7 ") != std::string::npos);

    for (const char* at : {"0", "0.005", "0.01", "2.5", "4.01"}) {
      CAPTURE(at);
      auto j = replayJson(mcap, at);
      CHECK(j["facts"].get<std::vector<std::string>>() ==
            factsFromEventLog(dir / "events.jsonl", std::stod(at)));
      CHECK(j["q"].size() == 7);
      CHECK(j["joint_time"].get<double>() <= std::stod(at) + 1e-9);
    }
    auto bad = runRelact({"replay", mcap, "--at", "soon"});
    CHECK(bad.exitCode == 2);
    CHECK(bad.err.find("--at needs a time") != std::string::npos);
    auto missing = runRelact({"replay", dir / "nothing.mcap"});
    CHECK(missing.exitCode == 2);
    CHECK(missing.err.find("nothing.mcap") != std::string::npos);
  }

  TEST_CASE("a killed run leaves a recording readable up to its last chunk") {
    Scratch dir;
    std::ofstream(dir / "long.yaml")
        << "name: long\n"
           "world:\n  robot:\n    urdf: " << SOURCE_DIR << "/configs/robots/arm7.urdf\n"
           "kernel: { rate_hz: 100, clock: realtime, timeout: 60 }\n"
           "facts: ['(Timer){ duration=50 }']\n";
    Subprocess child({RELACT_BINARY, "run", dir / "long.yaml", "--record", dir / "long.mcap",
                      "--quiet", "--no-watch"});
    // Chunks close after each simulated second (about 80 KiB here): wait for the first, and a
    // little into the second, whatever the machine's load.
    auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    std::error_code ec;
    auto size = [&] {
      auto n = fs::file_size(dir / "long.mcap", ec);
      return ec ? 0 : n;
    };
    while (std::chrono::steady_clock::now() < deadline && size() < 20000)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    child.signal(SIGKILL);
    child.wait();
    auto j = replayJson(dir / "long.mcap", "end");
    auto facts = j["facts"].get<std::vector<std::string>>();
    CHECK(std::find(facts.begin(), facts.end(), "(running Timer)") != facts.end());
    CHECK(j["joint_time"].get<double>() >= 0.99);
    auto text = runRelact({"replay", dir / "long.mcap"});
    CHECK(text.err.find("ends before its footer") != std::string::npos);
  }

  TEST_CASE("--no-record writes no recording; --record with --no-record is a usage error") {
    Scratch dir;
    std::string scenario = std::string(SOURCE_DIR) + "/configs/relational/blocks.yaml";
    auto off = runRelact({"run", scenario, "--out", dir / "off", "--no-record", "--quiet"});
    CHECK(off.exitCode == 0);
    CHECK_FALSE(fs::exists(dir / "off/run.mcap"));
    auto named = runRelact({"run", scenario, "--record", dir / "named.mcap", "--quiet"});
    CHECK(named.exitCode == 0);
    CHECK(fs::exists(dir / "named.mcap"));
    auto both = runRelact({"run", scenario, "--record", dir / "x.mcap", "--no-record"});
    CHECK(both.exitCode == 2);
  }
}
