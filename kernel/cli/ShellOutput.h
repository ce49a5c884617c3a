#pragma once
// Lines for the shell's terminal from other threads (the kernel's fact changes, log lines of
// activities and workers). They wait here until the thread that owns the line editor prints
// them, so that nothing is written into the middle of the line being typed.
#include <cstdio>
#include <mutex>
#include <string>
#include <vector>

namespace relact::internal {

/// A self-pipe: notify() wakes a select() on readFd(). Async-signal-safe, so the SIGINT
/// handler can use it too.
class WakePipe {
 public:
  WakePipe();  // throws std::system_error when the pipe cannot be made
  ~WakePipe();
  WakePipe(const WakePipe&) = delete;
  WakePipe& operator=(const WakePipe&) = delete;
  int readFd() const { return fds_[0]; }
  void notify() const;
  void drain() const;

 private:
  int fds_[2] = {-1, -1};
};

struct ShellLine {
  std::FILE* stream;  ///< stdout for fact changes, stderr for log lines
  std::string text;   ///< without the newline
};

class ShellOutput {
 public:
  explicit ShellOutput(const WakePipe& wake) : wake_(wake) {}
  /// Safe from any thread.
  void post(std::FILE* stream, std::string text);
  std::vector<ShellLine> take();

 private:
  const WakePipe& wake_;
  std::mutex mutex_;
  std::vector<ShellLine> lines_;
};

}  // namespace relact::internal
