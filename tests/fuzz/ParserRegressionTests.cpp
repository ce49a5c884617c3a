// Bugs the fuzzers found (fuzz/RESULTS.md), each pinned with the exact message the fixed parser
// gives. The inputs that found them are in fuzz/corpus/<target>/ too (replayed by fuzz.replay).
#include <doctest/doctest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "TrajectoryReader.h"
#include "common/InputError.h"
#include "core/Scenario.h"
#include "komo/Specs.h"
#include "relact/ActivityException.h"
#include "world/WorldSpec.h"

using namespace relact::internal;
namespace fs = std::filesystem;

namespace {

std::string specsError(const std::string& yaml) {
  try {
    relact::komo::parseSpecs(yaml, "s.yaml");
  } catch (const relact::komo::SpecsError& e) {
    return e.what();
  }
  return "no error";
}

std::string worldError(const std::string& yaml) {
  try {
    parseWorldSpec(YAML::Load(yaml), "w.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

/// A file in a fresh temporary folder, removed with the object.
struct TempFile {
  explicit TempFile(const std::string& name, const std::string& text)
      : dir(fs::temp_directory_path() / ("relact-regress-" + std::to_string(::getpid()))),
        path((dir / name).string()) {
    fs::create_directories(dir);
    std::ofstream(path, std::ios::binary) << text;
  }
  ~TempFile() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
  fs::path dir;
  std::string path;
};

std::string scenarioError(const std::string& yaml) {
  TempFile f("s.yaml", yaml);
  try {
    loadScenario(f.path);
  } catch (const InputError& e) {
    std::string m = e.what();
    return m.substr(m.find("s.yaml"));
  }
  return "no error";
}

const std::string kSpecsHead = "T: 10\nduration: 1\nobjectives:\n  - { type: rest }\n";

}  // namespace

TEST_SUITE("fuzz.regressions") {
  TEST_CASE("KOMO specs: a key with a line break is escaped, the message stays one line") {
    CHECK(specsError(kSpecsHead + "\"constrai\\nts\": 1\n") ==
          "s.yaml:5:1: the KOMO specs file has an unknown key 'constrai\\nts' "
          "(expected one of: T, constraints, duration, k, objectives, output, smoothness_weight, "
          "solver, velocity_weight)");
  }

  TEST_CASE("KOMO specs and world: a list as a key is an error, not a yaml-cpp exception") {
    CHECK(specsError(kSpecsHead + "[1, 2]: 3\n") ==
          "s.yaml:5:1: the KOMO specs file has a list of 2 as a key, not a plain name");
    CHECK(specsError("T: 10\nduration: 1\nobjectives:\n  - { type: reach, target, [1, 2, 3] }\n") ==
          "s.yaml:4:28: objectives[0] has a list of 3 as a key, not a plain name");
    CHECK(worldError("objects: []\n[1, 2]: 3\n") ==
          "w.yaml:2:1: world has a list of 2 as a key, not a plain name");
  }

  TEST_CASE("KOMO specs: an integer beyond int's range is an error, not a conversion") {
    CHECK(specsError("T: 1e20\nduration: 1\nobjectives:\n  - { type: rest }\n") ==
          "s.yaml:1:4: T must be an integer in [2, 100000], not '1e20'");
    CHECK(specsError("T: .nan\nduration: 1\nobjectives:\n  - { type: rest }\n") ==
          "s.yaml:1:4: T must be an integer in [2, 100000], not '.nan'");
  }

  TEST_CASE("KOMO specs: an infinite duration is refused") {
    CHECK(specsError("T: 10\nduration: .inf\nobjectives:\n  - { type: rest }\n") ==
          "s.yaml:2:11: duration must be a finite number, not '.inf'");
  }

  TEST_CASE("scenario: max_chain_iterations beyond int's range is an error") {
    CHECK(scenarioError("name: x\nkernel: { max_chain_iterations: 1e300 }\n") ==
          "s.yaml:2:33: kernel.max_chain_iterations must be an integer in [1, 1000000000], not "
          "'1e300'");
  }

  TEST_CASE("scenario: NaN and infinity are refused where a number is read") {
    CHECK(scenarioError("name: x\nkernel: { timeout: .nan }\n") ==
          "s.yaml:2:20: kernel.timeout must be a finite number, not '.nan'");
    CHECK(
        worldError("objects:\n  - { name: b, shape: sphere, radius: 0.1, pos: [0, .inf, 0] }\n") ==
        "w.yaml:2:53: world.objects['b'].pos[1] must be a finite number, not '.inf'");
  }

  TEST_CASE("world: an object too large for Simbody's inertia is an error at its size") {
    CHECK(worldError("objects:\n  - { name: slab, shape: box, size: [1e300, 1, 1] }\n") ==
          "w.yaml:2:38: world.objects['slab'].size[0] must be at most 10000 m, not '1e300'");
  }

  TEST_CASE("scenario: YAML nested past yaml-cpp's depth limit names the limit") {
    const std::string deep = "facts: " + std::string(3000, '[') + std::string(3000, ']') + "\n";
    const std::string m = scenarioError(deep);
    CHECK(m.rfind("s.yaml:1:", 0) == 0);
    CHECK(m.find("YAML nested too deeply (more than") != std::string::npos);
  }

  TEST_CASE("trajectory: a carriage return inside a line is escaped in the message") {
    TempFile f("t.dat", "# relact\rtrajectory v1\n# joints: a b\n0 0 0\n");
    try {
      relact::runtrajectory::readTrajectory(f.path, {"a", "b"});
      FAIL("no error");
    } catch (const relact::FileException& e) {
      CHECK(
          std::string(e.what()) ==
          f.path +
              ":1:1: expected the header '# relact trajectory v1', got '# relact\\rtrajectory v1'");
    }
  }

  TEST_CASE("InputError: a message quoting text with line breaks stays one line") {
    const InputError e("f.yaml", 2, 3, "bad value 'a\nb\x1b'");
    CHECK(std::string(e.what()) == "f.yaml:2:3: bad value 'a\\nb\\x1b'");
  }
}
