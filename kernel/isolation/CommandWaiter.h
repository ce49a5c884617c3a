#pragma once
// How a relact-worker waits for the kernel's next command. Without the fast path it sleeps in
// the futex and the kernel wakes it for each command. With it (kernel.worker_spin_us > 0,
// docs/isolation.md) it busy-waits where a command is due, so that the kernel finds it awake,
// skips the wake-up and gets the answer sooner:
// - right after an answer: the next instance's step of the tick, or lockstep's next tick;
// - around the time the next tick's first command is due: the kernel announces each tick at
//   its start (before the world's step and the rules), and from those the child learns the
//   ticks' period and the lead-in to their first command; it sleeps until shortly before that
//   (an announcement, or a command, wakes it earlier) and busy-waits until shortly after.
// Every busy wait is bounded by the spin time (twice it around a tick), and it sleeps between.
#include <atomic>
#include <cstdint>

#include "isolation/SharedChannel.h"

namespace relact::internal {

class CommandWaiter {
 public:
  /// spinMicros <= 0: sleep only. `layout` holds the words both sides read.
  CommandWaiter(ChannelLayout& layout, double spinMicros) : layout_(layout) { setSpin(spinMicros); }
  void setSpin(double spinMicros);

  /// Returns when the command slot's `posted` differs from `done`, or within about 50 ms
  /// anyway (the caller looks again).
  void wait(std::uint32_t done);
  /// A command came.
  void arrived();
  /// Its answer is written.
  void answered() { answeredAt_ = steadySeconds(); }

 private:
  bool spinUntil(std::uint32_t done, double until, bool mindTheKernelsCpu);
  /// Takes up a new announcement; true when there was one.
  bool takeAnnouncement();
  /// When the next tick's first command is due, or 0 when that cannot be told.
  double nextCommandDue(double now) const;
  /// Sleeps until shortly before `due`, busy-waits until shortly after; true on a command.
  bool awaitDue(std::uint32_t done, double due);

  ChannelLayout& layout_;
  double spin_ = 0.0;                ///< seconds
  double answeredAt_ = 0.0;          ///< the last answer
  std::uint32_t announcements_ = 0;  ///< the kernel's tick announcements taken up
  double tickAt_ = 0.0;              ///< when the last announced tick started
  double period_ = 0.0;              ///< between the last two; 0: unknown
  bool awaitingFirst_ = false;       ///< no command yet since the last announcement
  double leadIn_ = 0.0;              ///< from a tick's start to its first command, on average
  double wakeLate_ = 0.0;            ///< how late a timed sleep ends, on average
};

}  // namespace relact::internal
