// Scenario files: valid ones load; bad ones are InputErrors naming the file and the line.
#include <doctest/doctest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "common/InputError.h"
#include "core/Scenario.h"
#include "komo/Specs.h"

using namespace relact::internal;
namespace fs = std::filesystem;

namespace {
std::string data(const char* name) {
  return std::string(TEST_DATA_DIR) + "/" + name;
}

InputError errorOf(const char* file) {
  try {
    loadScenario(data(file));
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no InputError for " << file);
  throw;
}
}  // namespace

TEST_CASE("a valid scenario loads with its settings, facts, rules and goal") {
  Scenario s = loadScenario(data("timer_goal.yaml"));
  CHECK(s.name == "timer_goal");
  CHECK(s.kernel.rateHz == 100);
  CHECK(s.kernel.clock == ClockMode::Lockstep);
  CHECK(s.kernel.timeout == 5);
  REQUIRE(s.facts.size() == 1);
  CHECK(s.facts[0].symbols == std::vector<std::string>{"Timer"});
  REQUIRE(s.goal);
  CHECK(s.goal->tupleString() == "(conv Timer second)");
  CHECK_FALSE(s.world.has_value());
}

TEST_CASE("an unknown key names the file, line, column and the known keys") {
  InputError e = errorOf("unknown_key.yaml");
  CHECK(e.file() == data("unknown_key.yaml"));
  CHECK(e.line() == 3);
  CHECK(e.column() == 1);
  CHECK(e.message().find("unknown key 'colour'") != std::string::npos);
  CHECK(e.message().find("kernel") != std::string::npos);
}

TEST_CASE("a wrong type names the key and its line") {
  InputError e = errorOf("wrong_type.yaml");
  CHECK(e.line() == 3);
  CHECK(e.message().find("kernel.rate_hz must be a number") != std::string::npos);
}

TEST_CASE("a malformed fact names its line in the scenario and the column in the fact") {
  InputError e = errorOf("bad_fact.yaml");
  CHECK(e.line() == 4);
  CHECK(e.message().find("(on a b") != std::string::npos);
}

TEST_CASE("an event without an action is an error at its line") {
  InputError e = errorOf("bad_event.yaml");
  CHECK(e.line() == 3);
  CHECK(e.message().find("exactly one of 'move', 'add' or 'remove'") != std::string::npos);
}

TEST_CASE("a missing scenario file is an InputError naming it") {
  InputError e = errorOf("no_such_file.yaml");
  CHECK(e.message().find("no such scenario file") != std::string::npos);
}

namespace {

/// A scenario file in a fresh temporary folder, removed with the object.
struct TempScenario {
  explicit TempScenario(const std::string& text)
      : dir(fs::temp_directory_path() / ("relact-scenario-" + std::to_string(::getpid()))),
        path((dir / "s.yaml").string()) {
    fs::create_directories(dir);
    std::ofstream(path, std::ios::binary) << text;
  }
  ~TempScenario() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
  fs::path dir;
  std::string path;
};

enum class FileKind { Scenario, World, Rules, KomoSpecs };

std::string kindName(FileKind kind) {
  switch (kind) {
    case FileKind::Scenario:
      return "scenario";
    case FileKind::World:
      return "world";
    case FileKind::Rules:
      return "rules";
    case FileKind::KomoSpecs:
      return "KOMO specs";
  }
  return "";
}

/// One mistake in one kind of file and the exact line relact gives for it.
struct Mistake {
  std::string mistake;
  FileKind kind;
  std::string yaml;
  int line, column;
  std::string message;
};

/// The world and the rules are read as part of a scenario, the KOMO specs on their own.
InputError errorIn(const Mistake& m) {
  try {
    if (m.kind == FileKind::KomoSpecs) {
      relact::komo::parseSpecs(m.yaml, "specs.yaml");
    } else {
      TempScenario file(m.yaml);
      loadScenario(file.path);
    }
  } catch (const InputError& e) {
    return e;
  }
  FAIL("no InputError for: " << m.yaml);
  throw;
}

const std::string kSpecs = "T: 10\nduration: 1\nobjectives:\n  - { type: rest }\n";

}  // namespace

TEST_SUITE("config.messages") {
  TEST_CASE("the same mistake is worded the same in every kind of file, at its line and column") {
    const std::vector<Mistake> table = {
        {"unknown key", FileKind::Scenario, "name: x\nkernel:\n  rate_hz: 10\n  colour: red\n", 4,
         3,
         "kernel has an unknown key 'colour' (expected one of: clock, max_chain_iterations, "
         "rate_hz, realtime, step_budget, step_timeout, timeout, worker_memory_mb, "
         "worker_spin_us, worker_wait)"},
        {"unknown key", FileKind::World, "world:\n  gravity: -9.81\n  colour: red\n", 3, 3,
         "world has an unknown key 'colour' (expected one of: contact, floor, gravity, objects, "
         "robot, simulation)"},
        {"unknown key", FileKind::Rules, "rules:\n  - { then: \"(x)\", colour: red }\n", 2, 20,
         "rules[0] has an unknown key 'colour' (expected one of: if, max_fires, name, then, "
         "vars)"},
        {"unknown key", FileKind::KomoSpecs, kSpecs + "colour: red\n", 5, 1,
         "the KOMO specs file has an unknown key 'colour' (expected one of: T, constraints, "
         "duration, k, objectives, output, smoothness_weight, solver, velocity_weight)"},

        {"text for a number", FileKind::Scenario, "kernel: { timeout: soon }\n", 1, 20,
         "kernel.timeout must be a number, not 'soon'"},
        {"text for a number", FileKind::World, "world:\n  gravity: soon\n", 2, 12,
         "world.gravity must be a number, not 'soon'"},
        {"text for a number", FileKind::Rules, "rules:\n  - { then: \"(x)\", max_fires: soon }\n",
         2, 31, "rules[0].max_fires must be an integer, not 'soon'"},
        {"text for a number", FileKind::KomoSpecs,
         "T: 10\nduration: soon\nobjectives:\n  - { type: rest }\n", 2, 11,
         "duration must be a number, not 'soon'"},

        {"NaN", FileKind::Scenario, "kernel: { timeout: .nan }\n", 1, 20,
         "kernel.timeout must be a finite number, not '.nan'"},
        {"NaN", FileKind::World, "world:\n  gravity: .nan\n", 2, 12,
         "world.gravity must be a finite number, not '.nan'"},
        {"NaN", FileKind::KomoSpecs, "T: 10\nduration: .nan\nobjectives:\n  - { type: rest }\n", 2,
         11, "duration must be a finite number, not '.nan'"},

        {"out of range", FileKind::Scenario, "kernel: { step_timeout: -1 }\n", 1, 25,
         "kernel.step_timeout must be positive, not '-1'"},
        {"out of range", FileKind::World,
         "world:\n  objects:\n    - { name: ball, shape: sphere, radius: -1 }\n", 3, 44,
         "world.objects['ball'].radius must be positive, not '-1'"},
        {"out of range", FileKind::KomoSpecs,
         "T: 10\nduration: -1\nobjectives:\n  - { type: rest }\n", 2, 11,
         "duration must be positive, not '-1'"},

        {"missing key", FileKind::Scenario, "events:\n  - { at: 1, move: box }\n", 2, 5,
         "events[0] needs 'to' ([x, y, z], where 'move' puts the object)"},
        {"missing key", FileKind::World, "world:\n  robot: { q0: [0] }\n", 2, 10,
         "world.robot needs 'urdf' (the robot's URDF file)"},
        {"missing key", FileKind::Rules, "rules:\n  - { name: a }\n", 2, 5,
         "rules[0] needs 'then' (its effects)"},
        {"missing key", FileKind::KomoSpecs, "T: 10\nobjectives:\n  - { type: rest }\n", 1, 1,
         "the KOMO specs file needs 'duration' (in seconds)"},

        {"map for a list", FileKind::Scenario, "facts: { a: 1 }\n", 1, 8,
         "facts must be a list, not a map"},
        {"map for a list", FileKind::World, "world:\n  objects: { a: 1 }\n", 2, 12,
         "world.objects must be a list, not a map"},
        {"map for a list", FileKind::Rules, "rules: { a: 1 }\n", 1, 8,
         "rules must be a list, not a map"},
        {"map for a list", FileKind::KomoSpecs, "T: 10\nduration: 1\nobjectives: { a: 1 }\n", 3, 13,
         "objectives must be a list, not a map"},

        {"wrong word", FileKind::Scenario, "kernel: { clock: fast }\n", 1, 18,
         "kernel.clock must be 'lockstep' or 'realtime', not 'fast'"},
        {"wrong word", FileKind::World, "world:\n  simulation: { integrator: verlet }\n", 2, 29,
         "world.simulation.integrator must be 'semi_explicit_euler' or 'rk_merson', not 'verlet'"},
        {"wrong word", FileKind::KomoSpecs,
         "T: 10\nduration: 1\nobjectives:\n  - { type: dance }\n", 4, 13,
         "objectives[0].type must be 'reach' or 'rest', not 'dance'"},
    };
    for (const Mistake& m : table) {
      CAPTURE(m.mistake);
      CAPTURE(kindName(m.kind));
      const InputError e = errorIn(m);
      CHECK(e.message() == m.message);
      CHECK(e.line() == m.line);
      CHECK(e.column() == m.column);
    }
  }

  TEST_CASE("KOMO's SpecsError is an InputError with the key") {
    try {
      relact::komo::parseSpecs("T: ten\nduration: 1\nobjectives:\n  - { type: rest }\n", "s.yaml");
      FAIL("no error");
    } catch (const relact::komo::SpecsError& e) {
      CHECK(e.key() == "T");
      CHECK(std::string(e.what()) == "s.yaml:1:4: T must be an integer in [2, 100000], not 'ten'");
    }
  }
}

TEST_CASE("the scenario holds its world parsed, so a bad world is refused when the file is read") {
  {
    TempScenario file(
        "world:\n  robot: { urdf: robots/arm.urdf, q0: [0, 1] }\n"
        "  objects:\n    - { name: box, shape: box, size: [1, 2, 3], fixed: true }\n");
    const Scenario s = loadScenario(file.path);
    REQUIRE(s.world.has_value());
    REQUIRE(s.world->robot.has_value());
    CHECK(s.world->robot->urdfPath == (file.dir / "robots/arm.urdf").string());
    CHECK(s.world->robot->q0.size() == 2);
    CHECK(s.world->robot->q0Where.line == 2);
    REQUIRE(s.world->objects.size() == 1);
    CHECK(s.world->objects[0].info.fixed);
    CHECK(s.world->scenarioFile == file.path);
  }
  {
    // Refused by the reader, before any world is built: `check` and `run` stop at the same line.
    TempScenario file("world:\n  objects:\n    - { name: box, shape: cone }\n");
    CHECK_THROWS_WITH_AS(loadScenario(file.path),
                         doctest::Contains("s.yaml:3:27: world.objects['box'].shape must be"),
                         InputError);
  }
  {
    TempScenario file("name: empty\nworld:\n");
    CHECK_FALSE(loadScenario(file.path).world.has_value());
  }
}

TEST_CASE("aliases that expand without bound are an error, not a hang or a crash") {
  // Each level repeats the one before ten times: 10^6 nodes from six short lines.
  std::string yaml = "x: &l0 [a, a, a, a, a, a, a, a, a, a]\n";
  for (int level = 1; level <= 5; ++level) {
    const std::string prev = "*l" + std::to_string(level - 1);
    yaml += "x" + std::to_string(level) + ": &l" + std::to_string(level) + " [";
    for (int i = 0; i < 10; ++i) yaml += (i ? ", " : "") + prev;
    yaml += "]\n";
  }
  TempScenario bomb(yaml);
  CHECK_THROWS_WITH_AS(loadScenario(bomb.path),
                       doctest::Contains("too large once its aliases are expanded"), InputError);
}
