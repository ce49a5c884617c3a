#pragma once
// Ctrl+C as the kernel takes it: the signal handler only counts; at a tick boundary the kernel
// thread asks what the requests mean. A second request within 2 s (or two at once) means quit.
#include <atomic>
#include <cstdint>

namespace relact::internal {

class InterruptRequests {
 public:
  enum class Action { None, Interrupt, Quit };

  /// Async-signal-safe.
  void request() {
    received_.fetch_add(1);
    pending_.fetch_add(1);
  }
  /// On the kernel thread: what the requests since the last call ask for, at wall time `now`.
  Action take(double now);
  /// A quit was asked for; the kernel no longer ticks.
  bool quitRequested() const { return quit_; }
  /// Requests not taken yet (the lockstep wait and the watchdog read it). Any thread.
  int pending() const { return pending_.load(); }
  /// Requests received so far, taken or not. Any thread.
  std::uint64_t received() const { return received_.load(); }
  /// Times take() found a request (a shell's wait gives up when this changes). Any thread.
  std::uint64_t handled() const { return handled_.load(); }

 private:
  std::atomic<int> pending_{0};
  std::atomic<std::uint64_t> received_{0};
  std::atomic<std::uint64_t> handled_{0};
  double lastInterruptWall_ = -1e9;
  bool quit_ = false;
};

}  // namespace relact::internal
