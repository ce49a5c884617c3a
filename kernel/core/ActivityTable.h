#pragma once
// The live activities: one host per activity fact (keyed by its tuple), stepped in the order
// they started, and the hosts whose worker did not stop in time ("zombies"), kept until it does.
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/ActivityHost.h"
#include "core/Logger.h"

namespace relact::internal {

class ActivityTable {
 public:
  /// What an instance of `type` is lent (including where it runs).
  using ServicesFor = std::function<KernelServices(const ActivityType& type)>;
  /// `workerStopTimeout`: how long stop() waits for a worker, in wall seconds.
  ActivityTable(Logger& logger, double workerStopTimeout, ServicesFor servicesFor);
  ActivityTable(const ActivityTable&) = delete;
  ActivityTable& operator=(const ActivityTable&) = delete;

  /// Builds, configures and starts an instance for `fact`; it steps after those started before.
  void start(const Fact& fact, const ActivityType& type);
  /// Destroys the instance; one whose worker does not stop in time becomes a zombie.
  void stop(const std::string& key);
  /// Destroys and rebuilds the instance for the same fact, as `type` (a reloaded build).
  void restart(const std::string& key, const ActivityType& type);
  /// Stops every instance in reverse order of start; waits for the zombies once more, then
  /// leaves those still running loaded (their code still runs).
  void stopAll();

  bool contains(const std::string& key) const { return hosts_.count(key) > 0; }
  /// The host of `key`, or null.
  ActivityHost* find(const std::string& key) const;
  bool empty() const { return hosts_.empty(); }
  std::size_t size() const { return hosts_.size(); }
  const std::vector<std::string>& startOrder() const { return startOrder_; }

  void step(double dt);
  /// Calls interruptHandler(signum) of every instance, in order of start.
  void interrupt(int signum);
  /// Destroys the zombies whose worker has finished meanwhile.
  void retryZombies();

  /// Lockstep: true while a worker runs that has been waited for less than `budget` wall s.
  bool workerWithinWait(double budget) const;
  /// Lockstep: adds `seconds` of waiting to every instance whose worker runs.
  void chargeWait(double seconds);

 private:
  Logger& logger_;
  double workerStopTimeout_;
  ServicesFor servicesFor_;
  std::map<std::string, std::unique_ptr<ActivityHost>> hosts_;
  std::vector<std::string> startOrder_;
  std::vector<std::unique_ptr<ActivityHost>> zombies_;
};

}  // namespace relact::internal
