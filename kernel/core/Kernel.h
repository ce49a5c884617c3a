#pragma once
// The relact kernel: relational state, rules, plugin loader, world and the activity spinner.
// A library (relact::kernel) that the command, the tests and the SDK test harness all use.
#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "core/ActivityHost.h"
#include "core/Logger.h"
#include "core/PluginLoader.h"
#include "core/PluginReloader.h"
#include "core/Scenario.h"
#include "core/SharedState.h"
#include "core/StepWatchdog.h"
#include "core/TickStatistics.h"
#include "isolation/WorkerPlacement.h"

namespace relact::internal {

class SimWorld;
class FactBridge;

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

enum class RunOutcome { Goal, Fail, Timeout, Quiescent, Interrupted, Stopped };

struct RunResult {
  RunOutcome outcome = RunOutcome::Timeout;
  std::string reason;
  double time = 0.0;
};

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
  std::string factOrigin(const std::string& fact) const;

  /// One scheduler tick: time advances, the world steps, activities step, facts settle.
  void tick();
  /// Ticks until the goal or a fail fact appears, the timeout passes, nothing is left to do
  /// (no goal, no activity, no pending event), or a second interrupt comes within 2 s.
  /// With untilStopped, "nothing left to do" does not end the run (a shell or a script keeps
  /// the kernel alive and adds facts later); timeout <= 0 means no timeout.
  RunResult run(double timeout, bool untilStopped = false);
  /// Makes run() return at the next tick boundary with RunOutcome::Stopped. Safe from any thread.
  void requestStop() { stopRequested_.store(true); }
  /// What SIGINT does: calls interruptHandler(signum) of every live activity. Async-signal-safe:
  /// only counts the request; the kernel thread handles it at the next tick.
  void requestInterrupt() {
    interruptsReceived_.fetch_add(1);
    interruptRequests_.fetch_add(1);
  }
  /// Interrupts handled so far (a shell's wait gives up when this changes).
  std::uint64_t interruptsHandled() const { return interruptsHandled_.load(); }
  /// Hot reload (SPEC §5) of the plugin that provides activity type `name`, or whose file has
  /// the stem or path `name`. The new build is loaded off the kernel thread and swapped in at a
  /// tick boundary; a refused build leaves the old one running and adds
  /// (error plugin STEM){ msg="..." }. Safe from any thread.
  void requestReload(const std::string& name);
  /// What SIGHUP does: reload every loaded plugin file. Async-signal-safe.
  void requestReloadAll() { reloadAllRequests_.fetch_add(1); }
  /// Plugin builds swapped in so far.
  std::uint64_t reloads() const { return reloads_.load(); }
  /// True while a requested or detected reload has not been swapped in (or refused) yet.
  bool reloadPending() const;
  /// True while the reloader is loading a new build (no tick is needed for that).
  bool reloadLoading() const { return reloader_.loading(); }
  /// True while restarted activities wait for their old worker to stop (ticks needed).
  bool restartsPending() const { return !restarting_.empty(); }
  /// Activity types and their files; safe from any thread.
  std::vector<ActivityType> pluginTypes() const { return loader_.types(); }

  /// Destroys every activity (destructors run), in reverse order of start.
  void shutdown();

  double time() const { return time_.load(); }
  double dt() const { return 1.0 / scenario_.kernel.rateHz; }
  std::uint64_t ticks() const { return tickCount_; }
  const TickStatistics& tickStatistics() const { return stats_; }
  std::size_t liveActivities() const { return hosts_.size(); }

 private:
  void warnAboutLikelyMistakes(const std::vector<std::string>& pluginFolders);
  void advanceClock();
  void advanceWorld();
  void fireScriptedEvents();
  void stepActivities();
  void settle();
  void publish(const StateChange& change);
  void react(const StateChange& change);
  void startActivity(const Fact& fact);
  void stopActivity(const std::string& key);
  void handleInterrupts();
  void waitForWorkersInLockstep();
  void retryZombies();
  void handleReloads();
  std::string reloadTarget(const std::string& name) const;
  void applyReload(PreparedReload& prepared);
  void refuseReload(const std::string& file, const std::string& reason);
  void startWaitingActivities(const std::string& file, const std::set<std::string>& types);
  void finishRestarts();
  void restart(const std::string& key);
  /// `pattern` with `_` and ?variables, as the goal and fail facts are given.
  bool matches(const ChangedFact& fact, const Fact& pattern) const;
  KernelServices services();
  /// Joins the scenario's share domain at the first tick (so `relact check` never does) and
  /// applies what other kernels shared since the last tick.
  void exchangeSharedFacts();
  void startSharing();
  void shareChange(const StateChange& change);
  void flushSharedFacts();
  void stopSharing();
  /// Where instances of `type` run (in process, or a worker process when isolated).
  ActivityPlacement* placementFor(const std::string& type);
  bool isolated(const std::string& type) const;
  void startWatchdog();
  /// The watchdog thread's end of a run whose kernel thread is stuck in plugin code.
  [[noreturn]] void takeOverStuckRun(const std::string& stuckIn, double seconds);

  KernelOptions options_;
  Scenario scenario_;
  Logger logger_;
  SharedState state_;
  std::unique_ptr<ForwardChainer> chainer_;
  PluginLoader loader_;
  std::vector<PluginError> refusals_;
  std::vector<std::string> scenarioWarnings_;
  std::unique_ptr<World> world_;
  SimWorld* simulation_ = nullptr;  ///< world_, as the kernel steps it
  std::map<std::string, std::unique_ptr<ActivityHost>> hosts_;
  std::vector<std::string> startOrder_;
  std::vector<std::unique_ptr<ActivityHost>> zombies_;
  PluginReloader reloader_;
  mutable std::mutex reloadMutex_;
  std::vector<std::string> reloadRequests_;  ///< names, from any thread
  std::atomic<int> reloadAllRequests_{0};
  std::atomic<std::uint64_t> reloads_{0};
  std::map<std::string, double> restarting_;  ///< activity key → wall deadline for its worker
  std::vector<FactListener> listeners_;
  std::vector<std::function<void()>> tickListeners_;
  std::vector<bool> eventFired_;
  std::vector<double> eventArmedAt_;
  std::atomic<double> time_{0.0};
  std::uint64_t tickCount_ = 0;
  TickStatistics stats_;
  std::atomic<int> interruptRequests_{0};
  std::atomic<std::uint64_t> interruptsHandled_{0};
  std::atomic<bool> stopRequested_{false};
  double lastInterruptWall_ = -1e9;
  double wallStart_ = 0.0;
  bool quitRequested_ = false;
  bool goalSeen_ = false;
  std::string failSeen_;
  bool changedThisTick_ = false;
  bool chainErrorReported_ = false;
  bool worldFailed_ = false;
  std::unique_ptr<FactBridge> share_;
  bool sharingStarted_ = false;
  mutable std::mutex shareMutex_;  ///< guards share_ for factOrigin from other threads
  // Isolation and the watchdog (docs/isolation.md). Declared last: destroyed first, before the
  // world that worker processes read.
  std::atomic<std::uint64_t> interruptsReceived_{0};
  std::unique_ptr<WorkerPlacement> workers_;
  StepWatchdog watchdog_{logger_};
};

const char* toString(RunOutcome outcome);

}  // namespace relact::internal
