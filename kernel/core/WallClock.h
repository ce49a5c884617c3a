#pragma once
// Wall-clock seconds on the monotonic clock, for deadlines, debouncing and tick timing.
#include <time.h>

#include <chrono>
#include <cstdint>

namespace relact::internal {

inline double wallSeconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

/// CLOCK_MONOTONIC (the clock of wallSeconds) in nanoseconds, for the realtime tick deadlines.
inline std::int64_t monotonicNanoseconds() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::int64_t>(now.tv_sec) * 1000000000 + now.tv_nsec;
}

}  // namespace relact::internal
