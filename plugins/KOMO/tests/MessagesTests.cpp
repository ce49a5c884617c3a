// What the KOMO activity says about set-ups that cannot go as meant (a real kernel, lockstep,
// the 7-DOF arm of configs/robots): warnings in the log before the first iteration, and an
// infeasible start as the error's message at once. ctest: plugin.KOMO.messages.
#include <doctest/doctest.h>
#include <relact/testing/Harness.h>
#include <cstdlib>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

using relact::testing::Harness;
using relact::testing::HarnessOptions;
namespace fs = std::filesystem;

namespace {

const char* const kTable =
    "    - { name: table, shape: box, size: [0.8, 0.8, 0.05], pos: [0.7, 0, 0.0], fixed: true }\n";
const char* const kObjA =
    "    - { name: objA, shape: sphere, radius: 0.03, pos: [0.55, 0.25, 0.055] }\n";
const char* const kObstacle =
    "    - { name: obstacle, shape: box, size: [0.05, 0.3, 0.3], pos: [0.5, 0, 0.175], "
    "fixed: true }\n";

std::string scenario(const std::string& objects, const std::string& endeff = "[0, 0, 0.1]") {
  return "kernel: { rate_hz: 100 }\n"
         "world:\n"
         "  robot:\n"
         "    urdf: robots/arm7.urdf\n"
         "    q0: [0, -0.4, 0, -2.0, 0, 1.6, 0.8]\n"
         "    frames: { endeff: { link: link7, pos: " +
         endeff +
         " } }\n"
         "  objects:\n" +
         objects;
}

/// A specs file in a fresh temporary folder: the reach 5 cm over `target` with a collision
/// constraint on `objects`.
class SpecsFile {
 public:
  SpecsFile(const std::string& target, const std::string& offset, const std::string& objects,
            double margin = 0.03) {
    dir_ = (fs::temp_directory_path() / "relact-komo-messages-XXXXXX").string();
    REQUIRE(mkdtemp(dir_.data()) != nullptr);
    std::ofstream(path()) << "T: 50\nduration: 4.0\nobjectives:\n"
                             "  - { type: reach, frame: endeff, target: "
                          << target << ", offset: " << offset
                          << " }\n  - { type: rest }\nconstraints:\n"
                             "  - { type: collision, margin: "
                          << margin << ", objects: " << objects
                          << " }\n  - { type: joint_limits, margin: 0.02 }\n";
  }
  ~SpecsFile() { fs::remove_all(dir_); }
  std::string path() const { return dir_ + "/specs.yaml"; }
  std::string fact() const { return "(KOMO){ specs=\"" + path() + "\" }"; }

 private:
  std::string dir_;
};

HarnessOptions options() {
  HarnessOptions o;
  o.baseDir = RELACT_CONFIGS_DIR;
  return o;
}

/// Runs KOMO until it has a final state; returns "conv", "error" or "fileerr".
std::string runKomo(Harness& h, const SpecsFile& specs) {
  h.fact(specs.fact());
  for (int i = 0; i < 300; ++i) {
    for (const char* state : {"conv", "error", "fileerr"})
      if (h.isTrue(std::string("(") + state + " KOMO)")) return state;
    h.tick();
  }
  return "still running";
}

std::vector<std::string> komoWarnings(const Harness& h) {
  std::vector<std::string> out;
  for (const std::string& line : h.log())
    if (line.find("warning") != std::string::npos && line.find("KOMO: ") != std::string::npos)
      out.push_back(line);
  return out;
}

bool logged(const std::vector<std::string>& lines, const std::string& text) {
  for (const std::string& l : lines)
    if (l.find(text) != std::string::npos) return true;
  return false;
}

std::string errorMessage(const Harness& h) {
  const auto f = h.query("(error KOMO)");
  return f.empty() ? std::string() : f.front();
}

}  // namespace

TEST_SUITE("messages") {
  TEST_CASE("the reference reach: no warning") {
    Harness h(scenario(std::string(kTable) + kObjA + kObstacle), {KOMO_PLUGIN}, options());
    const SpecsFile specs("objA", "[0, 0, 0.05]", "[table, obstacle]");
    CHECK(runKomo(h, specs) == "conv");
    CHECK(komoWarnings(h).empty());
  }

  TEST_CASE("a target at the centre of a fixed object: a warning names the target and object") {
    Harness h(scenario(std::string(kTable) + kObjA + kObstacle), {KOMO_PLUGIN}, options());
    const SpecsFile specs("obstacle", "[0, 0, 0]", "[table]");
    runKomo(h, specs);
    const auto warnings = komoWarnings(h);
    CHECK(logged(warnings,
                 "the target of reach endeff -> obstacle (0.500, 0.000, 0.175) lies 0.025 m "
                 "inside the fixed object 'obstacle'"));
  }

  TEST_CASE("an end-effector frame inside its own link's collision body: a warning") {
    // link7's collision cylinder has radius 5 cm and ends 4.5 cm along the link.
    Harness h(scenario(std::string(kTable) + kObjA + kObstacle, "[0, 0, 0.02]"), {KOMO_PLUGIN},
              options());
    const SpecsFile specs("objA", "[0, 0, 0.05]", "[table, obstacle]");
    runKomo(h, specs);
    CHECK(logged(komoWarnings(h),
                 "frame 'endeff' lies 0.050 m inside the collision body of its own link 'link7'"));
  }

  TEST_CASE("a start in collision: error KOMO naming the link, the object and the depth") {
    // A fixed post whose bottom face is 3 cm into link5 at q0.
    const std::string post =
        "    - { name: post, shape: box, size: [0.1, 0.1, 0.1], pos: [0.13, 0, 0.82], "
        "fixed: true }\n";
    Harness h(scenario(std::string(kTable) + kObjA + post), {KOMO_PLUGIN}, options());
    const SpecsFile specs("objA", "[0, 0, 0.05]", "[table, post]");
    CHECK(runKomo(h, specs) == "error");
    const std::string msg = errorMessage(h);
    INFO(msg);
    CHECK(msg.find("KOMO: the start configuration is in collision: 'link5' is 0.0") !=
          std::string::npos);
    CHECK(msg.find(" m inside 'post'") != std::string::npos);
    CHECK(msg.find("no feasible solution") == std::string::npos);
    // That nothing is iterated first is checked on komo_core (ProblemChecksTests.cpp).
  }

  TEST_CASE("a pair no motion can separate is named and left out; the plan converges") {
    // A desk under the base, its top 1.75 cm below link1, which only turns about its own axis.
    const std::string desk =
        "    - { name: desk, shape: box, size: [0.8, 0.8, 0.05], pos: [0.2, 0, 0.045], "
        "fixed: true }\n"
        "    - { name: objA, shape: sphere, radius: 0.03, pos: [0.55, 0.25, 0.1] }\n";
    Harness h(scenario(desk), {KOMO_PLUGIN}, options());
    const SpecsFile specs("objA", "[0, 0, 0.05]", "[desk]");
    CHECK(runKomo(h, specs) == "conv");
    const auto warnings = komoWarnings(h);
    REQUIRE(warnings.size() == 1);
    CHECK(logged(warnings,
                 "'link1' is 0.017 m from 'desk' at the start and no motion of the "
                 "joints moves it more than 0.000 m"));
    CHECK(logged(warnings, "left out of the collision constraint"));
  }
}
