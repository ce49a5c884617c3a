// The table of live activities on its own: start order, stop, restart, the lockstep wait and a
// worker that does not stop in time.
#include <doctest/doctest.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "core/ActivityTable.h"
#include "relational/FactParser.h"

using namespace relact::internal;
namespace fs = std::filesystem;

namespace {

struct Fixture {
  SharedState state;
  std::vector<std::string> log;
  Logger logger{[] { return 0.0; }};
  PluginLoader loader{(fs::temp_directory_path() / "relact-activity-table-tests").string()};
  ActivityTable table{logger, 0.05, [this](const ActivityType&) {
                        KernelServices s;
                        s.state = &state;
                        s.logger = &logger;
                        return s;
                      }};
  Fixture() {
    logger.setStream(nullptr);
    logger.setSink([this](const std::string& line) { log.push_back(line); });
    loader.loadFile(TEST_ACTIVITIES);
  }
  ~Fixture() { table.stopAll(); }
  void start(const std::string& text) {
    Fact fact = parseFact(text, "test");
    table.start(fact, *loader.find(fact.symbols.front()));
  }
  std::vector<std::string> steps(const std::string& counter) {
    return state.query({"steps", "Counter", counter});
  }
};

}  // namespace

TEST_CASE("instances step in the order they started; a stopped one is gone from the table") {
  Fixture f;
  f.start("(Counter a)");
  f.start("(Counter b)");
  CHECK(f.table.startOrder() == std::vector<std::string>{"(Counter a)", "(Counter b)"});
  f.table.step(0.01);
  f.table.step(0.01);
  CHECK(f.steps("a") == std::vector<std::string>{"(steps Counter a){ n=2 }"});
  f.table.stop("(Counter a)");
  CHECK_FALSE(f.table.contains("(Counter a)"));
  CHECK(f.table.find("(Counter a)") == nullptr);
  CHECK(f.table.size() == 1);
  f.table.step(0.01);
  CHECK(f.steps("a") == std::vector<std::string>{"(steps Counter a){ n=2 }"});
  CHECK(f.steps("b") == std::vector<std::string>{"(steps Counter b){ n=3 }"});
}

TEST_CASE("restart builds a fresh instance for the same fact, last in the start order") {
  Fixture f;
  f.start("(Counter a)");
  f.start("(Counter b)");
  f.table.step(0.01);
  f.table.step(0.01);
  f.table.restart("(Counter a)", *f.loader.find("Counter"));
  CHECK(f.table.startOrder() == std::vector<std::string>{"(Counter b)", "(Counter a)"});
  f.table.step(0.01);
  CHECK(f.steps("a") == std::vector<std::string>{"(steps Counter a){ n=1 }"});
}

TEST_CASE("lockstep waits for a running worker until its budget of wall time is used") {
  Fixture f;
  f.start("(Forever w)");
  CHECK(f.table.workerWithinWait(1.0));
  f.table.chargeWait(0.6);
  CHECK(f.table.workerWithinWait(1.0));
  f.table.chargeWait(0.6);
  CHECK_FALSE(f.table.workerWithinWait(1.0));
}

TEST_CASE("a worker that does not stop in time is reported and kept until it finishes") {
  Fixture f;
  f.start("(Forever z){ hang=0.3 }");
  f.table.stop("(Forever z)");  // the key is the tuple, without parameters
  CHECK(f.table.empty());
  bool reported = false;
  for (const std::string& line : f.log)
    reported = reported || line.find("the worker did not stop within 0.05 s") != std::string::npos;
  CHECK(reported);
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  f.table.retryZombies();
  f.table.stopAll();
  for (const std::string& line : f.log)
    CHECK(line.find("worker still running at shutdown") == std::string::npos);
}
