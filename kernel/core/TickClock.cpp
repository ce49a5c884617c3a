#include "core/TickClock.h"

#include <sys/prctl.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "core/WallClock.h"

namespace relact::internal {

void TickClock::advance() {
  ++ticks_;
  double t = static_cast<double>(ticks_) * dt_;
  if (mode_ == ClockMode::Realtime) waitForDeadline(t);
  time_.store(t);
}

void TickClock::waitForDeadline(double t) {
  if (ticks_ == 1) {
    wallStart_ = wallSeconds() - dt_;
    // The default timer slack (50 µs) is added to every sleep of the spinner's thread.
    prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
  }
  double deadline = wallStart_ + t;
  double now = wallSeconds();
  if (now < deadline) std::this_thread::sleep_for(std::chrono::duration<double>(deadline - now));
  statistics_.record(std::max(0.0, wallSeconds() - deadline));
}

}  // namespace relact::internal
