#pragma once
// Watches the kernel thread's calls into plugin code: a step slower than kernel.step_budget is
// logged with the activity's name and duration, and when Ctrl+C comes twice within 2 s while the
// kernel thread is stuck inside a plugin, a watchdog thread takes the kernel over (the stuck
// thread is parked if it ever returns) and ends the run cleanly without it.
#include <atomic>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "core/Logger.h"
#include "isolation/FatalSignalGuard.h"

namespace relact::internal {

class StepWatchdog {
 public:
  explicit StepWatchdog(Logger& logger) : logger_(logger) {}
  ~StepWatchdog();
  StepWatchdog(const StepWatchdog&) = delete;
  StepWatchdog& operator=(const StepWatchdog&) = delete;

  /// Wall seconds a step may take before it is logged; <= 0: never logged.
  void setBudget(double seconds) { budget_ = seconds; }

  /// Kernel thread: around every call into plugin code. `who` must live until leave().
  void enter(const std::string& who, const char* what);
  void leave();

  /// RAII form of enter/leave.
  class Call {
   public:
    Call(StepWatchdog* w, const std::string& who, const char* what) : w_(w) {
      if (w_) w_->enter(who, what);
    }
    ~Call() {
      if (w_) w_->leave();
    }
    Call(const Call&) = delete;
    Call& operator=(const Call&) = delete;

   private:
    StepWatchdog* w_;
  };

  /// Kernel thread: while this watchdog lives, a fatal signal in the process calls `onFatal`
  /// (FatalSignalGuard), which must end the process. Once; later calls do nothing.
  void guardFatalSignals(FatalSignalGuard::Handler onFatal);
  /// For a fatal signal's message: the call into plugin code the kernel thread is in (its
  /// activity's key and "activitySpinnerStep", ...); false when it is in the kernel's own code.
  bool inPlugin(std::string* who, std::string* what) const;
  /// inPlugin(), and the calling thread is the one that made that call (for exit()).
  bool inPluginOnThisThread(std::string* who, std::string* what) const;

  /// Starts the watchdog thread. `received` counts every interrupt ever requested
  /// (async-signal-safe to bump), `pending` those the kernel thread has not handled yet;
  /// `takeOver` runs on the watchdog thread when a second interrupt within 2 s finds the kernel
  /// thread inside plugin code, and must not return.
  void guardInterrupts(std::function<std::uint64_t()> received, std::function<int()> pending,
                       std::function<void(const std::string& stuckIn, double seconds)> takeOver);

 private:
  enum Phase : int { InKernel, InPlugin, TakenOver };
  struct Overruns {
    double lastReport = -1e9;
    int suppressed = 0;
  };
  void watch();
  void report(const std::string& who, const char* what, double seconds);

  Logger& logger_;
  double budget_ = 0.0;
  std::atomic<int> phase_{InKernel};
  std::atomic<double> enteredAt_{0.0};
  std::atomic<std::uint64_t> callNumber_{0};
  const std::string* who_ = nullptr;  ///< kernel thread only
  const char* what_ = "";             ///< kernel thread only
  pthread_t callThread_{};            ///< the thread of the call in progress
  std::mutex callMutex_;              ///< guards the copy of the call's name below
  std::string callName_;              ///< "activitySpinnerStep of (X)", for the watchdog thread
  std::map<std::string, Overruns> overruns_;  ///< kernel thread only

  std::function<std::uint64_t()> received_;
  std::function<int()> pending_;
  std::function<void(const std::string&, double)> takeOver_;
  std::atomic<bool> stopping_{false};
  std::thread thread_;
  std::unique_ptr<FatalSignalGuard> fatalSignals_;
};

}  // namespace relact::internal
