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
  /// Microseconds the CPUs may take to wake from idle while the run lasts, held through
  /// /dev/cpu_dma_latency (0: they poll instead of halting, which on a virtual machine also keeps
  /// the host from descheduling an idle vCPU); negative: the machine's idle states are left alone.
  int cpuLatencyUs = -1;
};

}  // namespace relact::internal
