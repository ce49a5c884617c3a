// Two kernels in one process share facts over Cyclone DDS on the loopback interface
// (docs/sharing.md): publication with parameters, removal, late joiners, no echo, origins.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <thread>

#include "LoopbackCyclone.h"
#include "common/InputError.h"
#include "core/Kernel.h"

namespace fs = std::filesystem;
using relact::internal::Kernel;
using relact::internal::KernelOptions;
using relact::internal::loadScenario;

namespace {

std::string scenarioFile(const std::string& name, const std::string& body) {
  relact::test::useLoopbackCyclone();
  static const fs::path dir = relact::test::temporaryFolder("scenarios");
  fs::path file = dir / (name + ".yaml");
  std::ofstream(file) << body;
  return file.string();
}

std::unique_ptr<Kernel> kernelFor(const std::string& name, const std::string& body) {
  KernelOptions options;
  options.loadBundledPlugins = false;
  options.logStream = nullptr;
  auto kernel = std::make_unique<Kernel>(options);
  kernel->load(loadScenario(scenarioFile(name, body)));
  return kernel;
}

const char* const kPerception = R"yaml(name: perception
kernel: { clock: lockstep, timeout: 0 }
share: { domain: 7, publish: ["(pose _)", "(on _ _)"], subscribe: ["(task _ _)"], lease: 2 }
)yaml";

const char* const kPlanner = R"yaml(name: planner
kernel: { clock: lockstep, timeout: 0 }
share: { domain: 7, publish: ["(task _ _)", "(pose _)"], subscribe: ["(pose _)", "(on _ _)"], lease: 2 }
rules:
  - { name: plan, vars: [X], if: ["(pose X)", "(on X table)"], then: ["(task reach X)"] }
)yaml";

/// Ticks every kernel until `done` holds; false after 10 wall seconds.
bool tickUntil(const std::vector<Kernel*>& kernels, const std::function<bool()>& done) {
  auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::chrono::steady_clock::now() < deadline) {
    for (Kernel* k : kernels) k->tick();
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

bool holds(const Kernel& k, const std::string& fact) {
  auto facts = k.facts();
  return std::find(facts.begin(), facts.end(), fact) != facts.end();
}

}  // namespace

TEST_CASE("a published fact arrives with its parameters, rules react, and its removal follows") {
  auto perception = kernelFor("perception", kPerception);
  auto planner = kernelFor("planner", kPlanner);
  std::vector<Kernel*> both{perception.get(), planner.get()};
  perception->addFact("(pose objA){ pos=[0.6, 0.25, 0.055] }");
  perception->addFact("(on objA table)");
  perception->addFact("(object objA)");  // not published
  REQUIRE(tickUntil(both, [&] { return planner->isTrue("(task reach objA)"); }));
  CHECK(holds(*planner, "(pose objA){ pos=[0.6, 0.25, 0.055] }"));
  CHECK(planner->factOrigin("(pose objA){ pos=[0.6, 0.25, 0.055] }") == "perception");
  CHECK(planner->factOrigin("(task reach objA)") == "");
  CHECK_FALSE(planner->isTrue("(object objA)"));
  // The planner's task goes back to the perception kernel, which subscribes to tasks.
  REQUIRE(tickUntil(both, [&] { return perception->isTrue("(task reach objA)"); }));
  CHECK(perception->factOrigin("(task reach objA)") == "planner");

  perception->addFact("(pose objA){ pos=[0.7, 0.25, 0.055] }");
  REQUIRE(tickUntil(both, [&] { return holds(*planner, "(pose objA){ pos=[0.7, 0.25, 0.055] }"); }));

  perception->addFact("(pose objA)!");
  REQUIRE(tickUntil(both, [&] { return !planner->isTrue("(pose objA)"); }));
  // The planner publishes (pose _) too, but never sent the perception kernel's fact back.
  for (int i = 0; i < 50; ++i) tickUntil(both, [] { return true; });
  CHECK_FALSE(perception->isTrue("(pose objA)"));
  CHECK_FALSE(planner->isTrue("(pose objA)"));
}

TEST_CASE("a kernel that joins late receives the facts that hold, not those removed") {
  auto perception = kernelFor("perception", kPerception);
  perception->addFact("(pose objA){ pos=[1, 2, 3] }");
  perception->addFact("(pose objB){ pos=[4, 5, 6] }");
  perception->addFact("(on objB table)");
  for (int i = 0; i < 5; ++i) perception->tick();
  perception->addFact("(pose objB)!");
  perception->tick();
  auto planner = kernelFor("planner", kPlanner);
  std::vector<Kernel*> both{perception.get(), planner.get()};
  REQUIRE(tickUntil(both, [&] { return planner->isTrue("(on objB table)"); }));
  REQUIRE(tickUntil(both, [&] { return planner->isTrue("(pose objA)"); }));
  CHECK(holds(*planner, "(pose objA){ pos=[1, 2, 3] }"));
  CHECK_FALSE(planner->isTrue("(pose objB)"));
}

TEST_CASE("a kernel that leaves takes its facts with it") {
  auto perception = kernelFor("perception", kPerception);
  auto planner = kernelFor("planner", kPlanner);
  perception->addFact("(pose objA){ pos=[1, 2, 3] }");
  REQUIRE(tickUntil({perception.get(), planner.get()}, [&] { return planner->isTrue("(pose objA)"); }));
  perception->shutdown();
  perception.reset();
  REQUIRE(tickUntil({planner.get()}, [&] { return !planner->isTrue("(pose objA)"); }));
  CHECK(planner->factOrigin("(pose objA)") == "");
}

TEST_CASE("share section errors name the file and the line") {
  auto bad = [](const std::string& share) {
    return scenarioFile("bad", "name: bad\nshare: " + share + "\n");
  };
  CHECK_THROWS_WITH_AS(loadScenario(bad("{ domain: 7, publish: [\"(pose _\"] }")),
                       doctest::Contains("share.publish"), relact::internal::InputError);
  CHECK_THROWS_WITH_AS(loadScenario(bad("{ domain: 300, publish: [\"(pose _)\"] }")),
                       doctest::Contains("share.domain must be an integer in [0, 232]"),
                       relact::internal::InputError);
  CHECK_THROWS_WITH_AS(loadScenario(bad("{ domain: 7 }")),
                       doctest::Contains("'publish' or 'subscribe'"), relact::internal::InputError);
  CHECK_THROWS_WITH_AS(loadScenario(bad("{ domian: 7, publish: [\"(pose _)\"] }")),
                       doctest::Contains("domian"), relact::internal::InputError);
  CHECK_THROWS_WITH_AS(loadScenario(bad("{ publish: [\"(pose _)!\"] }")),
                       doctest::Contains("cannot end in '!'"), relact::internal::InputError);
}

TEST_CASE("a fact two kernels share holds while either does, with the newest parameters") {
  const char* second = R"yaml(name: second
kernel: { clock: lockstep, timeout: 0 }
share: { domain: 7, publish: ["(pose _)"], lease: 2 }
)yaml";
  auto perception = kernelFor("perception", kPerception);
  auto other = kernelFor("second", second);
  auto planner = kernelFor("planner", kPlanner);
  std::vector<Kernel*> all{perception.get(), other.get(), planner.get()};
  perception->addFact("(pose objA){ pos=[1, 1, 1] }");
  REQUIRE(tickUntil(all, [&] { return holds(*planner, "(pose objA){ pos=[1, 1, 1] }"); }));
  other->addFact("(pose objA){ pos=[2, 2, 2] }");
  REQUIRE(tickUntil(all, [&] { return holds(*planner, "(pose objA){ pos=[2, 2, 2] }"); }));
  CHECK(planner->factOrigin("(pose objA)") == "second");
  other->addFact("(pose objA)!");
  REQUIRE(tickUntil(all, [&] { return holds(*planner, "(pose objA){ pos=[1, 1, 1] }"); }));
  CHECK(planner->factOrigin("(pose objA)") == "perception");
  perception->addFact("(pose objA)!");
  REQUIRE(tickUntil(all, [&] { return !planner->isTrue("(pose objA)"); }));
}

TEST_CASE("a second kernel with the same name is ignored with a warning") {
  const char* impostor = R"yaml(name: planner
kernel: { clock: lockstep, timeout: 0 }
share: { domain: 7, publish: ["(pose _)"], lease: 2 }
)yaml";
  auto planner = kernelFor("planner", kPlanner);
  std::vector<std::string> log;
  planner->logger().setSink([&](const std::string& line) { log.push_back(line); });
  auto other = kernelFor("impostor", impostor);
  other->addFact("(pose objA){ pos=[1, 1, 1] }");
  auto warned = [&] {
    return std::any_of(log.begin(), log.end(), [](const std::string& l) {
      return l.find("also named 'planner'") != std::string::npos;
    });
  };
  REQUIRE(tickUntil({planner.get(), other.get()}, warned));
  CHECK_FALSE(planner->isTrue("(pose objA)"));
}

TEST_CASE("a kernel whose DDS configuration is refused runs on alone with (error share)") {
  relact::test::useLoopbackCyclone();
  const std::string saved = std::getenv("CYCLONEDDS_URI");
  setenv("CYCLONEDDS_URI", "<CycloneDDS><Domain><NoSuchElement/></Domain></CycloneDDS>", 1);
  auto lonely = kernelFor("lonely", R"yaml(name: lonely
kernel: { clock: lockstep, timeout: 0 }
share: { domain: 9, publish: ["(pose _)"] }
)yaml");
  lonely->addFact("(pose objA)");
  lonely->tick();
  setenv("CYCLONEDDS_URI", saved.c_str(), 1);
  CHECK(lonely->isTrue("(error share)"));
  CHECK(lonely->query("(error share)").front().find("dds_create_domain") != std::string::npos);
  CHECK(lonely->isTrue("(pose objA)"));
}
