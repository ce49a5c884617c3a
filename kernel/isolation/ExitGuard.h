#pragma once
// exit() from plugin code in the kernel's own process: without this the run would end there
// and then, its final state never written. While a guard lives, an exit() on the thread that
// made it calls the guard's handler with the status (from the process's exit handlers, so the
// kernel's objects are still alive), on whichever thread called exit(); the handler decides
// whether that thread is in a plugin's call (the kernel's own exit goes on as before) and, if
// so, ends the run cleanly.
#include <functional>

namespace relact::internal {

class ExitGuard {
 public:
  /// Called with exit()'s status; returns to let the exit go on.
  using Handler = std::function<void(int status)>;
  /// One guard at a time: while one lives, another stays inert.
  explicit ExitGuard(Handler handler);
  ~ExitGuard();
  ExitGuard(const ExitGuard&) = delete;
  ExitGuard& operator=(const ExitGuard&) = delete;

 private:
  static void onExit(int status, void*);
  Handler handler_;
};

}  // namespace relact::internal
