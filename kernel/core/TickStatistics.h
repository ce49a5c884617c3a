#pragma once
// Realtime tick jitter: how late each tick started against its deadline. A histogram (1 µs bins
// below 10 ms, 1 ms bins to 10 s), so that a run of any length costs the same memory and the
// quantiles a fact reports every second cost the same time; the maximum is exact.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace relact::internal {

class TickStatistics {
 public:
  TickStatistics();
  /// A tick that started lateSeconds after its deadline (< 0 counts as 0).
  void record(double lateSeconds);
  std::size_t count() const { return count_; }
  /// The q-quantile (q in [0, 1]) to the bin's resolution; never above max(). 0 with no samples.
  double quantile(double q) const;
  double max() const { return max_; }
  /// Ticks at least overrunSeconds late (a whole period missed; set by the clock).
  std::size_t overruns() const { return overruns_; }
  void setOverrunThreshold(double seconds) { overrunSeconds_ = seconds; }
  /// The largest lateness since the last call (the fact's `recent_max_ms`).
  double takeRecentMax();

 private:
  std::vector<std::uint32_t> bins_;
  std::size_t count_ = 0;
  std::size_t overruns_ = 0;
  double max_ = 0.0;
  double recentMax_ = 0.0;
  double overrunSeconds_ = 0.0;
};

}  // namespace relact::internal
