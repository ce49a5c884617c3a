#pragma once
// The kernel's side of one live activity: the plugin instance, the library that holds its code,
// and the ActivityContext through which the activity reaches the kernel.
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/Logger.h"
#include "core/PluginLoader.h"
#include "core/SharedState.h"
#include "core/StepWatchdog.h"
#include "isolation/ActivityPlacement.h"
#include "relact/ActivityContext.h"
#include "relational/Fact.h"

namespace relact::internal {

/// What the kernel lends every activity.
struct KernelServices {
  SharedState* state = nullptr;
  Logger* logger = nullptr;
  World* world = nullptr;
  std::function<double()> time;
  std::string inputDir;
  std::string outputDir;
  /// Where the activity runs: nullptr for the kernel's own process.
  ActivityPlacement* placement = nullptr;
  /// Times the calls into plugin code; may be null.
  StepWatchdog* watchdog = nullptr;
};

class ActivityHost final : public ActivityContext {
 public:
  ActivityHost(const KernelServices& services, Fact fact, ActivityType type);
  ~ActivityHost() override;

  /// Builds the instance, configures it and sets RUNNING (or the state configure chose).
  void start();
  /// As start(), without starting a worker: what `relact check` does to see whether an
  /// activity accepts its fact and parameters. stop() it afterwards.
  void configureOnly();
  void step(double dt);
  void interrupt(int signum);
  /// Stops the worker (waiting up to timeout s) and destroys the instance; removes the state
  /// fact. Returns false when the worker did not stop: the instance is then kept alive
  /// (detached) and must be retried with tryDestroy().
  bool stop(double timeoutSeconds);
  bool tryDestroy(double timeoutSeconds);
  bool workerRunning() const;
  /// Hot reload: no more steps; asks the worker to stop without waiting. True when the
  /// instance can be destroyed now (no worker, or it has finished).
  bool suspendForReload();
  bool suspended() const { return suspended_; }
  /// The activity cannot go on (a worker that ignores a stop request): ERROR, no more steps.
  void markError(const std::string& message);
  /// Wall seconds the lockstep clock has waited for this activity's worker.
  double lockstepWait = 0.0;

  const Fact& fact() const { return fact_; }
  const std::string& key() const { return key_; }
  const std::string& typeName() const { return type_.name; }
  int stateNumber() const;

  // ActivityContext
  std::string applyFact(const std::string& text) override;
  int truth(const std::string& text, std::string* error) override;
  std::vector<std::string> query(const std::string& pattern, std::string* error) override;
  void setState(int statenum, const std::string& message) override;
  World* world() override { return services_.world; }
  double time() const override { return services_.time ? services_.time() : 0.0; }
  void log(LogLevel level, const std::string& message) override;
  std::string resolvePath(const std::string& path, bool output) const override;

 private:
  void fail(const Outcome& outcome, const char* where);
  void setKernelState(int statenum, const std::string& message, const std::string& signal = "");
  void writeState(int statenum, const std::string& message, const std::string& signal);
  ActivityPlacement& placement();
  void removeStateFact();

  KernelServices services_;
  Fact fact_;
  std::string key_;
  ActivityType type_;
  ActivityInstance* instance_ = nullptr;
  mutable std::mutex stateMutex_;
  int state_ = CONFIGURE;
  std::vector<std::string> stateTuple_;
  std::atomic<bool> detached_{false};
  // Written by the kernel thread, read where a worker process's requests are answered.
  std::atomic<bool> destructorMayApplyFacts_{false};
  std::atomic<bool> inDestructor_{false};
  bool failed_ = false;
  bool suspended_ = false;
};

/// The state fact for an activity's tuple: (conv Control pos endeff objA), (s243 X).
std::vector<std::string> stateTupleFor(int statenum, const std::vector<std::string>& activity);

}  // namespace relact::internal
