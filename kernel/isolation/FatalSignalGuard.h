#pragma once
// The last resort for activities that run in the kernel's own process: a segfault, bus error,
// SIGFPE, SIGILL or abort() in plugin code would end the run without its final state. While a
// guard lives, such a signal calls its handler instead, which ends the run cleanly (the events,
// the final state, one line saying which activity to isolate) and exits with 128 + the signal.
// The signal handler itself only wakes the guard's rescue thread (a semaphore post, which is
// async-signal-safe) and waits there; the handler runs on the rescue thread, outside signal
// context, while the faulting thread is parked. Best effort still: the crash may have broken the
// heap or left a lock held; a second fault, or 5 s without an end, ends the process by the
// signal (SIGALRM for the timeout).
#include <pthread.h>
#include <semaphore.h>
#include <signal.h>

#include <functional>
#include <string>
#include <thread>

namespace relact::internal {

class FatalSignalGuard {
 public:
  /// onKernelThread: the signal came on the thread that made the guard (the kernel's), not on
  /// one of an activity's own threads. The handler must not return.
  using Handler = std::function<void(int signum, bool onKernelThread)>;

  /// Installs the handlers (and an alternate stack for this thread, so that a stack overflow
  /// is caught too). One guard at a time.
  explicit FatalSignalGuard(Handler handler);
  /// Puts back the handlers there were before.
  ~FatalSignalGuard();
  FatalSignalGuard(const FatalSignalGuard&) = delete;
  FatalSignalGuard& operator=(const FatalSignalGuard&) = delete;

  /// The signals it catches.
  static constexpr int kSignals[] = {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT};

 private:
  static void onSignal(int signum);
  void rescue();
  Handler handler_;
  pthread_t thread_;
  void* altStack_ = nullptr;
  std::thread rescuer_;
};

/// What `relact run`'s emergency exit (KernelOptions::emergencyExit) prints and exits with: the
/// watchdog's second Ctrl+C by default; a fatal signal sets its own before the exit is called.
struct EmergencyExitReason {
  std::string message = "interrupted: interrupted twice while a plugin was stuck";
  int exitCode = 130;
};
EmergencyExitReason& emergencyExitReason();

}  // namespace relact::internal
