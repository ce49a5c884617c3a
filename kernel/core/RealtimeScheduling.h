#pragma once
// What a realtime run asks of the operating system (docs/realtime.md): SCHED_FIFO for the
// thread that ticks and locked, pre-faulted memory. Whatever the process may not have is a
// one-line warning and the run goes on without it; destruction gives the thread its old
// scheduling back and unlocks the memory when no other kernel of the process holds it.
#include <sched.h>
#include <sys/types.h>

#include <string>
#include <vector>

#include "core/RealtimeSettings.h"

namespace relact::internal {

class RealtimeScheduling {
 public:
  /// Applies `settings` to the calling thread and the process.
  explicit RealtimeScheduling(const RealtimeSettings& settings);
  ~RealtimeScheduling();
  RealtimeScheduling(const RealtimeScheduling&) = delete;
  RealtimeScheduling& operator=(const RealtimeScheduling&) = delete;

  /// What is in effect, e.g. "SCHED_FIFO priority 80, memory locked".
  std::string summary() const;
  /// One line for each part that the process was not permitted (or that failed).
  const std::vector<std::string>& warnings() const { return warnings_; }
  bool fifo() const { return fifo_; }
  bool memoryLocked() const { return memoryLocked_; }
  /// Whether the CPUs' wake-up latency is held at the settings' `cpuLatencyUs`.
  bool cpuLatencyHeld() const { return latencyFd_ >= 0; }

 private:
  void enterFifo(int priority);
  void lockMemory();
  void holdCpuLatency(int microseconds);

  pid_t thread_ = 0;
  int oldPolicy_ = SCHED_OTHER;
  sched_param oldParam_{};
  bool fifo_ = false;
  int priority_ = 0;
  bool memoryLocked_ = false;
  std::string memoryNote_;
  int latencyFd_ = -1;  // the PM QoS request lasts while this file stays open
  int latencyUs_ = 0;
  std::vector<std::string> warnings_;
};

}  // namespace relact::internal
