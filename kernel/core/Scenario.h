#pragma once
// A scenario file (docs/scenario.md), validated whole, its world included: unknown keys and
// wrong types are InputErrors, so `relact check` and `relact run` refuse the same files.
#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/RealtimeSettings.h"
#include "core/ScenarioFacts.h"
#include "relational/Fact.h"
#include "relational/RuleSet.h"
#include "share/ShareSettings.h"
#include "world/WorldSpec.h"

namespace relact::internal {

enum class ClockMode { Lockstep, Realtime };

struct KernelSettings {
  double rateHz = 100.0;
  ClockMode clock = ClockMode::Lockstep;
  double timeout = 30.0;  ///< kernel seconds; <= 0 means none
  int maxChainIterations = 0;  // 0: no cap; a looping rule set is stopped regardless
  /// Lockstep: wall seconds to hold simulated time for a worker before treating it as a
  /// background job.
  double workerWait = 5.0;
  /// Wall seconds a step may take before it is logged; <= 0: one tick (1 / rate_hz).
  double stepBudget = 0.0;
  /// Isolated activities: wall seconds a call into plugin code may take before the worker
  /// process is killed.
  double stepTimeout = 1.0;
  /// Isolated activities: resident memory of a worker process, in MB, before it is killed;
  /// <= 0: no limit.
  double workerMemoryMb = 2048.0;
  /// Isolated activities: microseconds the kernel and a worker process busy-wait for each
  /// other before sleeping (the fast path); 0: futex wake-ups only.
  double workerSpinUs = 50.0;
  /// Realtime clock only: SCHED_FIFO, locked memory, the busy wait (docs/realtime.md).
  RealtimeSettings realtime;
};

/// A scripted change: at a time, or `after` seconds once `when` holds; moves an object, or adds
/// or removes a fact.
struct ScriptedEvent {
  std::optional<double> at;
  std::optional<Fact> when;
  double after = 0.0;
  std::string moveObject;
  Eigen::Vector3d to = Eigen::Vector3d::Zero();
  std::optional<Fact> fact;  ///< add (or remove when negated)
  int line = 0;
};

struct Scenario {
  std::string file;  ///< as given
  std::string dir;   ///< folder of the file; relative paths start here
  std::string name;
  std::optional<WorldSpec> world;  ///< parsed; empty when the scenario has no world
  KernelSettings kernel;
  std::vector<std::string> pluginPaths;  ///< resolved
  std::vector<std::string> isolate;      ///< plugins.isolate: types that run in worker processes
  ScenarioFacts facts;  ///< `facts:`, as text until the kernel interns it
  RuleSet rules;
  std::vector<ScriptedEvent> events;
  std::optional<Fact> goal;
  std::vector<Fact> fail;
  /// planning.actions: go-fact predicate -> activity fact template ($1 the first argument).
  std::map<std::string, std::string> planningActions;
  std::optional<ShareSettings> share;  ///< facts shared with other kernels (docs/sharing.md)
};

/// Reads and validates a scenario file. Throws InputError naming the file, line and column.
Scenario loadScenario(const std::string& file);

}  // namespace relact::internal
