#pragma once
// Hot reload (docs/hot-reload.md), the kernel thread's half: requests from any thread are
// turned into builds by the PluginReloader; at a tick boundary a new build is swapped in and the
// live instances of its types are destroyed and recreated for the very same facts.
#include <atomic>
#include <cstdint>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "core/ActivityTable.h"
#include "core/Logger.h"
#include "core/PluginLoader.h"
#include "core/PluginReloader.h"
#include "core/SharedState.h"

namespace relact::internal {

class ReloadCoordinator {
 public:
  /// `workerStopTimeout`: how long a restarted instance's worker may take to stop, wall s.
  ReloadCoordinator(PluginLoader& loader, ActivityTable& activities, SharedState& state,
                    Logger& logger, double debounceSeconds, double workerStopTimeout);

  /// Reloads these plugin files when they change on disk, and loads a new one in `folders`.
  /// Returns the folders that cannot be watched, with the reason.
  std::vector<std::string> watch(const std::vector<std::string>& files,
                                 const std::vector<std::string>& folders);
  /// Reload of the plugin that provides activity type `name`, or whose file has the stem or
  /// path `name`. Safe from any thread.
  void request(const std::string& name);
  /// Reload of every loaded plugin file. Async-signal-safe.
  void requestAll() { allRequests_.fetch_add(1); }

  /// At a tick boundary, on the kernel thread: swaps in the builds that are ready and restarts
  /// the instances whose old worker has stopped.
  void handle();

  /// Plugin builds swapped in so far.
  std::uint64_t reloads() const { return reloads_.load(); }
  /// A requested or detected reload not swapped in (or refused) yet.
  bool pending() const;
  /// The reloader is loading a new build (no tick is needed for that).
  bool loading() const { return reloader_.loading(); }
  /// Restarted instances wait for their old worker to stop (ticks needed).
  bool restartsPending() const { return !restarting_.empty(); }

 private:
  void takeRequests();
  std::string targetFile(const std::string& name) const;
  void apply(PreparedReload& prepared);
  bool liveInstancesOf(const std::vector<std::string>& oldTypes,
                       const std::set<std::string>& newTypes, const std::string& file,
                       std::vector<std::string>& affected);
  void restartAfterReload(const std::string& file, const std::vector<std::string>& affected);
  void refuse(const std::string& file, const std::string& reason);
  void startWaitingActivities(const std::string& file, const std::set<std::string>& types);
  void finishRestarts();
  void restart(const std::string& key);

  PluginLoader& loader_;
  ActivityTable& activities_;
  SharedState& state_;
  Logger& logger_;
  double workerStopTimeout_;
  PluginReloader reloader_;
  mutable std::mutex mutex_;
  std::vector<std::string> requests_;  ///< names, from any thread
  std::atomic<int> allRequests_{0};
  std::atomic<std::uint64_t> reloads_{0};
  std::map<std::string, double> restarting_;  ///< activity key → wall deadline for its worker
};

}  // namespace relact::internal
