// The reference experiment's reach around the obstacle on a third-party arm with real STL meshes
// (the KUKA iiwa in RELACT_THIRD_PARTY_ROBOTS/kuka_iiwa_meshes): KOMO plans against the spheres
// fitted to the meshes' hulls, runTrajectory executes the plan in the simulation, which collides
// with the same spheres, and nothing touches the table or the obstacle on the way.
// Exits 77 (ctest: skipped) when the folder is absent.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>
#include <stdlib.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "Subprocess.h"

namespace fs = std::filesystem;

namespace {

std::string urdfPath() {
  return std::string(RELACT_THIRD_PARTY_ROBOTS) + "/kuka_iiwa_meshes/model.urdf";
}

/// SPEC §9's normal variant with the meshed iiwa instead of arm7, and a contact sensor.
std::string scenario() {
  return R"yaml(name: iiwa_meshes_reach
world:
  robot:
    urdf: )yaml" + urdfPath() + R"yaml(
    q0: [0, -0.4, 0, -2.0, 0, 1.6, 0.8]
    frames: { endeff: { link: lbr_iiwa_link_7, pos: [0, 0, 0.1] } }
  objects:
    - { name: table,    shape: box,    size: [0.8, 0.8, 0.05], pos: [0.7, 0, 0.0],   fixed: true }
    - { name: objA,     shape: sphere, radius: 0.03,           pos: [0.55, 0.25, 0.055] }
    - { name: obstacle, shape: box,    size: [0.05, 0.3, 0.3], pos: [0.5, 0, 0.175], fixed: true }
kernel: { rate_hz: 100, clock: lockstep, timeout: 30 }
facts:
  - '(KOMO){ specs=")yaml" + std::string(KOMO_CONFIG_DIR) + R"yaml(/reach_objA.yaml" }'
  - '(ContactSensor){ objects="table obstacle" }'
rules:
  - { name: run_after_plan, if: ["(conv KOMO)"], then: ["(KOMO)!", "(runTrajectory)"] }
goal: "(conv runTrajectory)"
fail: ["(fileerr KOMO)", "(error KOMO)", "(fileerr runTrajectory)", "(moveerr runTrajectory)",
       "(error runTrajectory)"]
)yaml";
}

}  // namespace

TEST_CASE("the meshed iiwa reaches around the obstacle: plan, execute, no contact on the way") {
  std::string dir = (fs::temp_directory_path() / "relact-iiwa-XXXXXX").string();
  REQUIRE(mkdtemp(dir.data()) != nullptr);
  const std::string file = dir + "/iiwa_meshes.yaml", events = dir + "/events.jsonl";
  std::ofstream(file) << scenario();
  const auto r = relact::test::runRelact(
      {"run", file, "--out", dir, "--events", events, "--quiet"});
  const std::string log = relact::test::readFile(events);
  INFO(r.out << r.err);
  CHECK(r.exitCode == 0);
  CHECK(log.find("(conv KOMO)") != std::string::npos);
  CHECK(log.find("(conv runTrajectory)") != std::string::npos);
  CHECK(log.find("(running ContactSensor)") != std::string::npos);
  CHECK(log.find("(contact ") == std::string::npos);  // the plan kept its margin in the simulation
  // No mesh was approximated: the loader found and used every STL.
  CHECK(r.err.find("approximated") == std::string::npos);
  CHECK(r.out.find("approximated") == std::string::npos);
  fs::remove_all(dir);
}

int main(int argc, char** argv) {
  if (!fs::exists(urdfPath())) {
    std::printf("skipped: %s is absent (set RELACT_THIRD_PARTY_ROBOTS)\n", urdfPath().c_str());
    return 77;
  }
  doctest::Context context(argc, argv);
  return context.run();
}
