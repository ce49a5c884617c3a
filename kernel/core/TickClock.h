#pragma once
// The scheduler's clock: each tick advances kernel time by 1/rate_hz. In lockstep mode that is
// all; in realtime mode a tick first waits for its wall-clock deadline (a sleep to shortly
// before it, then a bounded busy wait) and records how late it started (TickStatistics). The
// first realtime tick puts the ticking thread on SCHED_FIFO and locks memory as far as the
// process may (RealtimeScheduling, docs/realtime.md).
#include <atomic>
#include <cstdint>
#include <memory>

#include "core/Logger.h"
#include "core/RealtimeScheduling.h"
#include "core/RealtimeSettings.h"
#include "core/Scenario.h"
#include "core/TickStatistics.h"

namespace relact::internal {

class TickClock {
 public:
  void configure(double rateHz, ClockMode mode) {
    dt_ = 1.0 / rateHz;
    mode_ = mode;
    statistics_.setOverrunThreshold(dt_);
  }
  /// How a realtime run schedules the ticking thread and waits; what it may not have goes to
  /// `logger` as a warning, what is in effect as an info line.
  void configureRealtime(const RealtimeSettings& settings, Logger* logger) {
    realtime_ = settings;
    logger_ = logger;
  }
  /// Starts the next tick (kernel thread).
  void advance();

  /// Kernel time in seconds; safe from any thread.
  double time() const { return time_.load(); }
  double dt() const { return dt_; }
  bool realtime() const { return mode_ == ClockMode::Realtime; }
  std::uint64_t ticks() const { return ticks_; }
  const TickStatistics& statistics() const { return statistics_; }
  TickStatistics& statistics() { return statistics_; }
  /// Realtime: how long each tick's work took, from its start to the next tick's wait.
  const TickStatistics& workStatistics() const { return work_; }

 private:
  void startRealtime();
  void waitForDeadline(double t);

  double dt_ = 1.0 / KernelSettings{}.rateHz;
  ClockMode mode_ = KernelSettings{}.clock;
  std::atomic<double> time_{0.0};
  std::uint64_t ticks_ = 0;
  RealtimeSettings realtime_;
  Logger* logger_ = nullptr;
  std::unique_ptr<RealtimeScheduling> scheduling_;
  std::int64_t startNs_ = 0;  ///< CLOCK_MONOTONIC at kernel time 0
  std::int64_t spinNs_ = 0;
  std::int64_t tickStartNs_ = 0;
  TickStatistics statistics_;
  TickStatistics work_;
};

}  // namespace relact::internal
