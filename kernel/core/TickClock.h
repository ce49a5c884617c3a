#pragma once
// The scheduler's clock: each tick advances kernel time by 1/rate_hz. In lockstep mode that is
// all; in realtime mode a tick first sleeps until its wall-clock deadline and records how late
// it woke (TickStatistics).
#include <atomic>
#include <cstdint>

#include "core/Scenario.h"
#include "core/TickStatistics.h"

namespace relact::internal {

class TickClock {
 public:
  void configure(double rateHz, ClockMode mode) {
    dt_ = 1.0 / rateHz;
    mode_ = mode;
  }
  /// Starts the next tick (kernel thread).
  void advance();

  /// Kernel time in seconds; safe from any thread.
  double time() const { return time_.load(); }
  double dt() const { return dt_; }
  std::uint64_t ticks() const { return ticks_; }
  const TickStatistics& statistics() const { return statistics_; }

 private:
  void waitForDeadline(double t);

  double dt_ = 1.0 / KernelSettings{}.rateHz;
  ClockMode mode_ = KernelSettings{}.clock;
  std::atomic<double> time_{0.0};
  std::uint64_t ticks_ = 0;
  double wallStart_ = 0.0;
  TickStatistics statistics_;
};

}  // namespace relact::internal
