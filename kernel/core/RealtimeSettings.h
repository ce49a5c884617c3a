#pragma once
// kernel.realtime (docs/realtime.md): how the kernel thread of a realtime run is scheduled and
// how it waits for each tick's deadline. Lockstep runs ignore it.

namespace relact::internal {

struct RealtimeSettings {
  /// SCHED_FIFO priority of the thread that ticks (1..99); 0 keeps the normal scheduler.
  int priority = 80;
  /// mlockall and pre-faulting of the stack and heap the loop uses.
  bool lockMemory = true;
  /// Wall seconds before each deadline at which the sleep ends and a busy wait takes over, so
  /// that the wake-up latency of the machine does not make the tick late; 0: sleep only.
  double spinSeconds = 200e-6;
};

}  // namespace relact::internal
