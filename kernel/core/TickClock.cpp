#include "core/TickClock.h"

#include <sys/prctl.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <string>

#include "core/WallClock.h"

namespace relact::internal {
namespace {

void sleepUntil(std::int64_t ns) {
  timespec until{static_cast<time_t>(ns / 1000000000), static_cast<long>(ns % 1000000000)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &until, nullptr) == EINTR) {
  }
}

inline void cpuRelax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

void spinUntil(std::int64_t ns) {
  while (monotonicNanoseconds() < ns) cpuRelax();
}

}  // namespace

void TickClock::advance() {
  ++ticks_;
  double t = static_cast<double>(ticks_) * dt_;
  if (mode_ == ClockMode::Realtime) waitForDeadline(t);
  time_.store(t);
}

void TickClock::startRealtime() {
  // The default timer slack (50 µs) is added to every sleep of a thread on the normal
  // scheduler (SCHED_FIFO threads have none).
  prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
  scheduling_ = std::make_unique<RealtimeScheduling>(realtime_);
  spinNs_ = std::llround(std::clamp(realtime_.spinSeconds, 0.0, dt_) * 1e9);
  if (logger_) {
    for (const std::string& w : scheduling_->warnings()) logger_->warning("kernel", w);
    logger_->info("kernel", "realtime: " + scheduling_->summary() + ", busy wait " +
                                std::to_string(spinNs_ / 1000) + " us before each deadline");
  }
  startNs_ = monotonicNanoseconds() - std::llround(dt_ * 1e9);  // tick 1 is due now
}

void TickClock::waitForDeadline(double t) {
  if (ticks_ == 1)
    startRealtime();
  else
    work_.record(static_cast<double>(monotonicNanoseconds() - tickStartNs_) * 1e-9);
  const std::int64_t deadline = startNs_ + std::llround(t * 1e9);
  // Sleep to shortly before the deadline, then spin: the machine's wake-up latency falls into
  // the spin, not into the tick.
  const std::int64_t wake = deadline - spinNs_;
  if (monotonicNanoseconds() < wake) sleepUntil(wake);
  if (spinNs_ > 0) spinUntil(deadline);
  tickStartNs_ = monotonicNanoseconds();
  statistics_.record(static_cast<double>(tickStartNs_ - deadline) * 1e-9);
}

}  // namespace relact::internal
