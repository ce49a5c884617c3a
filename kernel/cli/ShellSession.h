#pragma once
// One `relact shell` session: the kernel ticks on its own thread; this thread owns the
// terminal and waits in select() on stdin and on a self-pipe that the kernel's output and the
// SIGINT handler write to.
#include <atomic>
#include <string>
#include <thread>
#include <vector>

#include "cli/ShellLineEditor.h"
#include "cli/ShellOutput.h"
#include "cli/ShellTimelineFilter.h"
#include "core/Kernel.h"

namespace relact::internal {

class ShellSession {
 public:
  /// `timeout` in kernel seconds, <= 0 for none. The kernel must be loaded.
  ShellSession(Kernel& kernel, ShellOutput& output, const WakePipe& wake, TimelineFilter& filter,
               double timeout);
  ~ShellSession();
  ShellSession(const ShellSession&) = delete;
  ShellSession& operator=(const ShellSession&) = delete;

  /// Runs until quit, end of input, a second Ctrl+C within 2 s, or the timeout. Returns the
  /// exit code: 0 after quit or end of input, 130 interrupted, 1 timeout or a kernel failure.
  int run();

 private:
  void startKernel();
  void waitForInput();
  void onLine(const std::string& line);
  void printPending();
  int finish();

  Kernel& kernel_;
  ShellOutput& output_;
  const WakePipe& wake_;
  TimelineFilter& filter_;
  double timeout_;
  std::unique_ptr<LineEditor> editor_;
  std::thread kernelThread_;
  std::atomic<bool> kernelDone_{false};
  RunResult result_;
  bool quit_ = false;
};

}  // namespace relact::internal
