#include "cli/ActivityInputCheck.h"

#include <filesystem>
#include <functional>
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

/// Visits every fact a run of the scenario can add by itself, in a stable order (the
/// scenario's facts one at a time: there may be 10^6 of them).
void forEachFactARunCanAdd(const Scenario& s, const std::function<void(const Fact&)>& visit) {
  for (const Fact& f : s.facts) visit(f);
  for (const Fact& f : s.rules.facts()) visit(f);
  for (const Rule& r : s.rules)
    for (const Fact& f : r.effects)
      if (!f.negated) visit(f);
  for (const ScriptedEvent& e : s.events)
    if (e.fact && !e.fact->negated) visit(*e.fact);
}

}  // namespace

std::vector<std::string> checkActivityInputs(const Scenario& scenario, const std::string& outputDir,
                                             relact::World* world) {
  std::vector<std::string> problems;
  std::set<std::string> seen;  // a file named by several facts is read once
  relact::Robot* robot = world ? world->robot() : nullptr;
  forEachFactARunCanAdd(scenario, [&](const Fact& fact) {
    const Fact* f = &fact;
    if (f->symbols.empty()) return;
    const std::string& type = f->symbols.front();
    if (type == "KOMO") {
      auto specs = f->params.string("specs");
      if (!specs) return;  // KOMO itself reports the missing parameter as (fileerr KOMO)
      const std::string path = resolve(scenario.dir, *specs);
      if (!seen.insert(path).second) return;
      try {
        komo::loadSpecs(path);
      } catch (const komo::SpecsError& e) {
        problems.push_back(std::string(e.what()) + " (KOMO specs named by " + toString(*f) + ")");
      }
    } else if (type == "runTrajectory" && robot) {
      const std::string path = resolve(outputDir, f->params.stringOr("file", "trajectory.dat"));
      if (!fs::exists(path) || !seen.insert(path).second) return;
      try {
        runtrajectory::readTrajectory(path, robot->model().jointNames());
      } catch (const relact::FileException& e) {
        problems.push_back(std::string(e.what()) + " (trajectory named by " + toString(*f) + ")");
      }
    }
  });
  return problems;
}

}  // namespace relact::internal
