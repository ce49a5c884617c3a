#pragma once
// The relact kernel: relational state, rules, plugin loader, world and the activity spinner.
// A library (relact::kernel) that the command, the tests and the SDK test harness all use.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/ActivityTable.h"
#include "core/FactSharing.h"
#include "core/InterruptRequests.h"
#include "core/Logger.h"
#include "core/PluginLoader.h"
#include "core/ReloadCoordinator.h"
#include "core/RunMonitor.h"
#include "core/Scenario.h"
#include "core/ScriptedEvents.h"
#include "core/SharedState.h"
#include "core/StepWatchdog.h"
#include "core/TickClock.h"
#include "isolation/ExitGuard.h"
#include "isolation/WorkerPlacement.h"

namespace relact::internal {

class SimWorld;

struct KernelOptions {
  /// Extra plugin folders, loaded after the bundled folder (their types come on top).
  std::vector<std::string> pluginFolders;
  /// Single plugin files to load after the folders.
  std::vector<std::string> pluginFiles;
  bool loadBundledPlugins = true;
  std::string outputDir = ".";
  /// Where plugin files are copied before loading; default: a fresh folder under /tmp.
  std::string cacheDir;
  /// How long a worker may take to stop when its activity is removed, in wall seconds.
  double workerStopTimeout = 2.0;
  /// Reload a plugin when its file changes on disk (inotify on the plugin folders).
  bool watchPlugins = false;
  /// How long a changed plugin file must stay quiet before it is loaded, in wall seconds.
  double reloadDebounce = 0.3;
  std::FILE* logStream = stderr;
  /// Activity types that run in relact-worker processes (--isolate), besides the scenario's
  /// plugins.isolate; isolateAll puts every type there (--isolate-all).
  std::vector<std::string> isolate;
  bool isolateAll = false;
  /// Called on the watchdog thread when a second Ctrl+C within 2 s finds the kernel thread stuck
  /// inside plugin code, after the pending changes went to the listeners: writes what the run
  /// must leave behind and ends the process (it must not return). Unset: no watchdog thread.
  std::function<void()> emergencyExit;
};

struct FactEvent {
  double time;
  ChangeOp op;
  std::string fact;
};
using FactListener = std::function<void(const FactEvent&)>;

/// One tick: interrupts, reloads, the clock, the world, scripted events, shared facts, then the
/// activities between two settlings of the facts. The parts, each in its own file:
///   TickClock          kernel time, realtime pacing
///   ActivityTable      the live activities, their start order, zombies
///   ReloadCoordinator  hot reload at tick boundaries
///   ScriptedEvents     the scenario's timed events
///   RunMonitor         goal, fail and the stop policy: why and when run() ends
///   InterruptRequests  Ctrl+C, counted by the signal handler, taken at tick boundaries
///   FactSharing        facts shared with other kernels
class Kernel {
 public:
  explicit Kernel(KernelOptions options = {});
  ~Kernel();
  Kernel(const Kernel&) = delete;
  Kernel& operator=(const Kernel&) = delete;

  /// Builds the world, loads plugins of the scenario's folders, rules, facts and events.
  /// Throws InputError for a bad world description.
  void load(const Scenario& scenario);
  const Scenario& scenario() const { return scenario_; }
  const std::vector<PluginError>& pluginRefusals() const { return refusals_; }
  /// For `relact check` (KernelCheck.cpp): builds and configures, then destroys, an instance for
  /// every initial fact that names an activity type, without ticking or starting a worker;
  /// returns the ones that ended in error, fileerr or moveerr, as their state facts.
  std::vector<std::string> configureInitialActivities();
  /// What load() found suspicious but valid (ScenarioWarnings.h); also logged as warnings.
  const std::vector<std::string>& scenarioWarnings() const { return scenarioWarnings_; }
  PluginLoader& plugins() { return loader_; }
  Logger& logger() { return logger_; }
  World* world();
  /// The scenario's goal and fail facts and the stop policy (a shell turns stopping off here).
  RunMonitor& monitor() { return monitor_; }

  void addListener(FactListener listener) { listeners_.push_back(std::move(listener)); }
  /// Called at the end of every tick on the kernel thread (the recorder samples the world).
  void addTickListener(std::function<void()> listener) {
    tickListeners_.push_back(std::move(listener));
  }

  /// Adds a fact (or removes it with a trailing '!'), as a shell or script does; takes effect
  /// at the next tick. Throws InputError on a malformed fact. Safe from any thread.
  void addFact(const std::string& text);
  bool isTrue(const std::string& text) const;
  std::vector<std::string> query(const std::string& pattern) const;
  std::vector<std::string> facts() const { return state_.sortedFacts(); }
  /// The share name of the kernel a fact came from (docs/sharing.md), "" for a fact of this
  /// kernel. Safe from any thread.
  std::string factOrigin(const std::string& fact) const { return sharing_.originOf(fact); }

  /// One scheduler tick: time advances, the world steps, activities step, facts settle.
  void tick();
  /// Ticks until the monitor ends the run (RunMonitor.h): the goal or a fail fact appears, the
  /// timeout passes, nothing is left to do (no goal, no activity, no pending event), a stop is
  /// requested, or a second interrupt comes within 2 s. timeout <= 0 means no timeout.
  RunResult run(double timeout);
  /// Makes run() return at the next tick boundary with RunOutcome::Stopped. Safe from any thread.
  void requestStop() { monitor_.requestStop(); }
  /// What SIGINT does: calls interruptHandler(signum) of every live activity. Async-signal-safe:
  /// only counts the request; the kernel thread handles it at the next tick.
  void requestInterrupt() { interrupts_.request(); }
  /// Interrupts handled so far (a shell's wait gives up when this changes).
  std::uint64_t interruptsHandled() const { return interrupts_.handled(); }
  /// Hot reload (docs/hot-reload.md) of the plugin that provides activity type `name`, or whose
  /// file has the stem or path `name`. The new build is loaded off the kernel thread and swapped
  /// in at a tick boundary; a refused build leaves the old one running and adds
  /// (error plugin STEM){ msg="..." }. Safe from any thread.
  void requestReload(const std::string& name) { reloads_.request(name); }
  /// What SIGHUP does: reload every loaded plugin file. Async-signal-safe.
  void requestReloadAll() { reloads_.requestAll(); }
  /// Plugin builds swapped in so far.
  std::uint64_t reloads() const { return reloads_.reloads(); }
  /// True while a requested or detected reload has not been swapped in (or refused) yet.
  bool reloadPending() const { return reloads_.pending(); }
  /// True while the reloader is loading a new build (no tick is needed for that).
  bool reloadLoading() const { return reloads_.loading(); }
  /// True while restarted activities wait for their old worker to stop (ticks needed).
  bool restartsPending() const { return reloads_.restartsPending(); }
  /// Activity types and their files; safe from any thread.
  std::vector<ActivityType> pluginTypes() const { return loader_.types(); }

  /// Destroys every activity (destructors run), in reverse order of start.
  void shutdown();

  double time() const { return clock_.time(); }
  double dt() const { return clock_.dt(); }
  std::uint64_t ticks() const { return clock_.ticks(); }
  const TickStatistics& tickStatistics() const { return clock_.statistics(); }
  /// Realtime: how long each tick's work took (the lateness's other half).
  const TickStatistics& tickWorkStatistics() const { return clock_.workStatistics(); }

 private:
  void loadPlugins();
  std::vector<std::string> pluginFolders() const;
  void watchPlugins(const std::vector<std::string>& folders);
  void warnAboutUnknownIsolatedTypes();
  void warnAboutLikelyMistakes(const std::vector<std::string>& pluginFolders);
  void applyInitialFacts();
  void advanceWorld();
  void stepActivities() { activities_.step(dt()); }
  void settle();
  void publish(const StateChange& change);
  void react(const StateChange& change);
  void startActivity(const Fact& fact);
  void handleInterrupts();
  void waitForWorkersInLockstep();
  bool idle() const;
  KernelServices services();
  /// services() for an instance of `type`, with where it runs.
  KernelServices servicesFor(const ActivityType& type);
  /// Where instances of `type` run (in process, or a worker process when isolated).
  ActivityPlacement* placementFor(const std::string& type);
  bool isolated(const std::string& type) const;
  void startWatchdog();
  /// With an emergency exit (relact run, the shell): from now on exit() in a plugin's call ends
  /// the run as a fatal signal does.
  void guardExit();
  /// exit(status) from plugin code during a call, on the calling thread: ends the run as a
  /// fatal signal does (exitGuard_'s handler).
  void endRunOnPluginExit(int status);
  /// Marks the activity the kernel thread is calling, writes the events so far and ends the
  /// run by options_.emergencyExit with `line` and `exitCode`.
  [[noreturn]] void endRunFromPlugin(const std::string& who, const std::string& line,
                                     const std::string& errorMessage, int exitCode);
  /// Realtime runs (KernelRealtime.cpp): the (tick_lateness) fact, the summary line at the end.
  void reportTickLateness();
  void logTickLatenessSummary();
  /// The watchdog thread's end of a run whose kernel thread is stuck in plugin code.
  [[noreturn]] void takeOverStuckRun(const std::string& stuckIn, double seconds);

  KernelOptions options_;
  TickClock clock_;
  Scenario scenario_;
  Logger logger_;
  SharedState state_;
  std::unique_ptr<ForwardChainer> chainer_;
  PluginLoader loader_;
  std::vector<PluginError> refusals_;
  std::vector<std::string> scenarioWarnings_;
  std::unique_ptr<World> world_;
  SimWorld* simulation_ = nullptr;  ///< world_, as the kernel steps it
  bool worldFailed_ = false;
  RunMonitor monitor_;
  ScriptedEvents events_{state_, logger_};
  std::vector<FactListener> listeners_;
  std::vector<std::function<void()>> tickListeners_;
  ActivityTable activities_;
  ReloadCoordinator reloads_;
  FactSharing sharing_{state_, logger_};
  InterruptRequests interrupts_;
  bool changedThisTick_ = false;
  bool chainErrorReported_ = false;
  bool latenessSummaryLogged_ = false;
  // Isolation and the watchdog (docs/isolation.md). Declared last: destroyed first, before the
  // world that worker processes read.
  std::unique_ptr<WorkerPlacement> workers_;
  StepWatchdog watchdog_{logger_};
  std::unique_ptr<ExitGuard> exitGuard_;  ///< exit() in an activity's call (docs/isolation.md)
};

}  // namespace relact::internal
