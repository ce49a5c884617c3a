// Robots tried (docs/world.md's table): for each URDF, the time to load it and build its
// simulation, its degrees of freedom, the real-time factor standing still under the joint driver
// (on the floor; a floating base stands on its feet), and what the loader repaired or
// approximated. Usage: robots_bench ROUNDS URDF...
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "world/SimWorld.h"
#include "world/UrdfRobot.h"

using namespace relact::internal;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int count(const std::vector<std::string>& lines, const std::string& text) {
  int n = 0;
  for (const std::string& line : lines) n += line.find(text) != std::string::npos;
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s ROUNDS URDF...\n", argv[0]);
    return 2;
  }
  const int rounds = std::max(1, std::atoi(argv[1]));
  constexpr double kSimulated = 2.0;  // s standing still per round
  std::printf("| robot | links | DOF (q) | free base | load + build | real-time factor standing "
              "still | repaired / approximated |\n|---|---:|---:|---|---:|---:|---|\n");
  for (int i = 2; i < argc; ++i) {
    WorldSpec spec;
    spec.robot = RobotSpec{};
    spec.robot->urdfPath = argv[i];
    std::vector<double> load, factor;
    std::vector<std::string> warnings;
    int dof = 0, links = 0;
    bool floating = false;
    for (int r = 0; r < rounds; ++r) {
      auto start = std::chrono::steady_clock::now();
      auto world = SimWorld::create(spec);
      load.push_back(secondsSince(start));
      warnings = world->warnings();
      const relact::KinematicModel& model = world->robot()->model();
      dof = model.dof();
      links = static_cast<int>(model.linkNames().size());
      floating = model.floatingLink() >= 0;
      start = std::chrono::steady_clock::now();
      world->advanceTo(kSimulated);
      factor.push_back(kSimulated / secondsSince(start));
    }
    const int inertias = count(warnings, "unphysical inertia");
    const int meshes = count(warnings, "approximated");
    // "kuka_iiwa_meshes/model.urdf" says more than "model.urdf".
    std::string name = argv[i];
    const std::size_t slash = name.find_last_of('/');
    const std::size_t folder = slash == std::string::npos || slash == 0
                                   ? std::string::npos
                                   : name.find_last_of('/', slash - 1);
    name = name.substr(folder == std::string::npos ? slash + 1 : folder + 1);
    std::printf("| %s | %d | %d | %s | %.0f ms | %.1fx | %d inertias repaired, %d meshes "
                "approximated, %zu warnings |\n",
                name.c_str(), links, dof, floating ? "yes" : "no", 1e3 * median(load),
                median(factor), inertias, meshes, warnings.size());
  }
  return 0;
}
