#pragma once
// The last resort for activities that run in the kernel's own process: a segfault, bus error,
// SIGFPE, SIGILL or abort() in plugin code would end the run without its final state. While a
// guard lives, such a signal calls its handler instead, which ends the run cleanly (the events,
// the final state, one line saying which activity to isolate) and exits with 128 + the signal.
// Best effort: the handler runs in a signal handler, so it may itself fail when the heap is
// what broke; a second fault, or 5 s without an end, ends the process by the signal.
#include <pthread.h>
#include <signal.h>

#include <functional>
#include <string>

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
  Handler handler_;
  pthread_t thread_;
  void* altStack_ = nullptr;
};

/// What `relact run`'s emergency exit (KernelOptions::emergencyExit) prints and exits with: the
/// watchdog's second Ctrl+C by default; a fatal signal sets its own before the exit is called.
struct EmergencyExitReason {
  std::string message = "interrupted: interrupted twice while a plugin was stuck";
  int exitCode = 130;
};
EmergencyExitReason& emergencyExitReason();

}  // namespace relact::internal
