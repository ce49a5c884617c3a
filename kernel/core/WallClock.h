#pragma once
// Wall-clock seconds on the monotonic clock, for deadlines, debouncing and tick timing.
#include <chrono>

namespace relact::internal {

inline double wallSeconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

}  // namespace relact::internal
