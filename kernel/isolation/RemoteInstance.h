#pragma once
// An activity instance that lives in a relact-worker: every call goes over the channel, and a
// child that dies or hangs turns into a failed Outcome instead of taking the kernel along.
#include <memory>

#include "isolation/WorkerProcess.h"

namespace relact::internal {

class RemoteInstance final : public ActivityInstance {
 public:
  /// Creates the instance in the child; on failure *out says why and ok() is false.
  RemoteInstance(std::shared_ptr<WorkerProcess> process, const std::string& typeName,
                 Outcome* out);

  Activity& activity() noexcept override { return *shadow_; }
  Outcome configure(ActivityContext* context, const std::string& fact,
                    const std::vector<std::string>& symbols, const Params& params) noexcept override;
  Outcome start() noexcept override;
  Outcome step(double dt) noexcept override;
  Outcome interrupt(int signum) noexcept override;
  bool stopWorker(double timeoutSeconds) noexcept override;
  bool workerRunning() const noexcept override;
  bool workerFailed() const noexcept override { return workerFailed_; }
  Outcome destroy() noexcept override;

  /// The signal that ended the child, once it has ended; "" while it runs.
  std::string processFault() const;
  const std::shared_ptr<WorkerProcess>& process() const { return process_; }

 private:
  /// Sends `command` (its code and this instance's id are written first by the caller) and
  /// reads an Outcome and the worker status from the answer.
  Outcome send(const WireWriter& command, const char* what, double timeout);
  Outcome lost(const char* what) const;
  /// Appends to a Start or Step command the statenum the kernel wrote into the shadow, when it
  /// changed (a flag, then the value): the child sets it before the call, in the same round trip.
  void writeStatenum(WireWriter& command);
  std::string label(const char* what) const;

  std::shared_ptr<WorkerProcess> process_;
  std::uint32_t id_ = 0;
  std::string fact_;
  bool workerRunning_ = false;
  bool workerFailed_ = false;
  bool attached_ = false;
  int forwardedStatenum_ = CONFIGURE;
  WireWriter stepCommand_;
  /// Only statenum is used: the kernel writes the state it sets here, as for a local activity.
  /// (Held by pointer: Activity's destructor may throw, this class's may not.)
  std::unique_ptr<Activity> shadow_ = std::make_unique<Activity>();
};

}  // namespace relact::internal
