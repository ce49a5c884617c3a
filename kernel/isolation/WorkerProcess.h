#pragma once
// The kernel's side of one relact-worker child: starts it, sends it commands from the kernel's
// thread and waits for the answers (killing it when one does not come in time), answers its
// activities' requests on a service thread, and notices how it died.
#include <sys/types.h>

#include <atomic>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "isolation/SharedChannel.h"
#include "isolation/WireFormat.h"
#include "relact/ActivityContext.h"
#include "relact/World.h"

namespace relact::internal {

struct WorkerLimits {
  /// Wall seconds a call into plugin code (configure, step, interrupt, destructor) may take
  /// before the child is killed (kernel.step_timeout).
  double stepTimeout = 1.0;
  /// Resident memory of the child, in MB, before it is killed; <= 0: no limit
  /// (kernel.worker_memory_mb).
  double memoryMb = 0.0;
  /// The relact-worker executable.
  std::string executable;
  /// Folder the child copies its plugin file to before loading it.
  std::string cacheDir;
  /// The fast path (kernel.worker_spin_us): microseconds either side busy-waits for the other
  /// before it sleeps in the futex; 0: pure futex wake-ups.
  double spinMicros = 0.0;
  /// Whether the child busy-waits too (around the tick it expects next); the placement grants
  /// that to fewer children than there are CPUs, so that spinning never starves the kernel.
  bool workerSpins = false;
};

/// How a worker process ended.
struct WorkerFault {
  std::string signal;  ///< "SIGSEGV", "SIGABRT", "SIGKILL", ... or "exit"
  std::string what;    ///< "died of SIGSEGV (Segmentation fault)", "step did not return within 1 s"
  std::string during;  ///< the call in flight, "activitySpinnerStep of (Faulty segv)", or ""
  std::uint32_t instance = 0;  ///< the instance whose call was in flight, 0 for none
  bool killed = false;         ///< by the kernel (timeout, memory): `what` says it all
};

class WorkerProcess {
 public:
  /// Starts relact-worker for activity type `typeName` from `pluginFile` and hands it the world
  /// (which must outlive this object). Throws std::runtime_error when it cannot start.
  WorkerProcess(const std::string& typeName, const std::string& pluginFile, World* world,
                WorkerLimits limits);
  ~WorkerProcess();
  WorkerProcess(const WorkerProcess&) = delete;
  WorkerProcess& operator=(const WorkerProcess&) = delete;

  /// Names a call for the fault message: "step of (X a)". Both strings must outlive the call.
  struct CallName {
    const char* what;
    const std::string* of = nullptr;
  };
  /// Sends a command and waits for its answer (kernel thread only); *answer reads it in place,
  /// valid until the next call. False when the child is dead or was killed on the way (fault()
  /// says how). Nothing is allocated and the only system calls are one futex wake and wait, so
  /// that a tick pays little more than the two context switches.
  bool call(const WireWriter& command, std::uint32_t instance, CallName during,
            double timeoutSeconds, WireReader* answer);
  bool alive();
  std::optional<WorkerFault> fault() const;
  /// Ends a Step command with the robot's state when the world has moved since this child got
  /// it last (a RobotSync code, then the state). Kernel thread only.
  void writeRobotState(WireWriter& command);
  /// The fast path: a tick starts (kernel thread, before the world's step and the rules), so
  /// that a child granted busy-waiting wakes now and is awake when the tick's steps come.
  void announceTick();
  /// Kills the child (SIGKILL); `what` becomes the fault's description.
  void terminate(const std::string& what) { kill(what); }

  /// A new instance id, its requests answered by `context` (nullptr: not yet).
  std::uint32_t attach(ActivityContext* context);
  void bind(std::uint32_t instance, ActivityContext* context);
  /// No more requests reach the context after this returns.
  void detach(std::uint32_t instance);
  std::size_t attached() const;

  const std::string& pluginFile() const { return pluginFile_; }
  const WorkerLimits& limits() const { return limits_; }
  pid_t pid() const { return pid_; }

 private:
  void spawn(const std::string& typeName);
  void serveRequests();
  void answer(WireReader& in, WireWriter& out);
  /// Non-blocking: records the fault when the child has ended. True while it runs.
  bool reap();
  void kill(const std::string& what);
  bool overMemory();
  static std::string callName(CallName name);
  void recordExit(int status);

  std::string pluginFile_;
  World* world_;
  WorkerLimits limits_;
  SharedChannel channel_;
  pid_t pid_ = -1;
  mutable std::mutex faultMutex_;  ///< guards pid reaping and fault_
  bool reaped_ = false;
  std::atomic<bool> ended_{false};  ///< reaped_, readable without the lock
  std::optional<WorkerFault> fault_;
  std::string pendingKill_;  ///< why the kernel killed it, for the fault
  CallName during_{nullptr};  ///< the call in flight (kernel thread writes, under faultMutex_)
  std::uint32_t duringInstance_ = 0;
  double robotSentAt_ = -1.0;  ///< the world time of the robot state the child has, kernel thread
  mutable std::mutex contextsMutex_;
  std::map<std::uint32_t, ActivityContext*> contexts_;
  std::uint32_t nextId_ = 1;
  std::atomic<bool> stopping_{false};
  std::thread service_;
};

/// "SIGSEGV" for 11; "signal 42" for a number without a name.
std::string signalName(int signum);

}  // namespace relact::internal
