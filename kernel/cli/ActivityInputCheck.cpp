#include "cli/ActivityInputCheck.h"

#include <filesystem>
#include <set>

#include "TrajectoryReader.h"
#include "komo/Specs.h"
#include "relact/ActivityException.h"
#include "relational/Fact.h"

namespace relact::internal {
namespace fs = std::filesystem;

namespace {

std::string resolve(const std::string& base, const std::string& path) {
  fs::path p(path);
  return p.is_absolute() ? p.string() : (fs::path(base) / p).lexically_normal().string();
}

/// Every fact a run of the scenario can add by itself, in a stable order.
std::vector<const Fact*> factsARunCanAdd(const Scenario& s) {
  std::vector<const Fact*> out;
  for (const Fact& f : s.facts) out.push_back(&f);
  for (const Fact& f : s.rules.facts()) out.push_back(&f);
  for (const Rule& r : s.rules)
    for (const Fact& f : r.effects)
      if (!f.negated) out.push_back(&f);
  for (const ScriptedEvent& e : s.events)
    if (e.fact && !e.fact->negated) out.push_back(&*e.fact);
  return out;
}

}  // namespace

std::vector<std::string> checkActivityInputs(const Scenario& scenario, const std::string& outputDir,
                                             relact::World* world) {
  std::vector<std::string> problems;
  std::set<std::string> seen;  // a file named by several facts is read once
  relact::Robot* robot = world ? world->robot() : nullptr;
  for (const Fact* f : factsARunCanAdd(scenario)) {
    if (f->symbols.empty()) continue;
    const std::string& type = f->symbols.front();
    if (type == "KOMO") {
      auto specs = f->params.string("specs");
      if (!specs) continue;  // KOMO itself reports the missing parameter as (fileerr KOMO)
      const std::string path = resolve(scenario.dir, *specs);
      if (!seen.insert(path).second) continue;
      try {
        komo::loadSpecs(path);
      } catch (const komo::SpecsError& e) {
        problems.push_back(std::string(e.what()) + " (KOMO specs named by " + toString(*f) + ")");
      }
    } else if (type == "runTrajectory" && robot) {
      const std::string path = resolve(outputDir, f->params.stringOr("file", "trajectory.dat"));
      if (!fs::exists(path) || !seen.insert(path).second) continue;
      try {
        runtrajectory::readTrajectory(path, robot->model().jointNames());
      } catch (const relact::FileException& e) {
        problems.push_back(std::string(e.what()) + " (trajectory named by " + toString(*f) + ")");
      }
    }
  }
  return problems;
}

}  // namespace relact::internal
