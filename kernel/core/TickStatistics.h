#pragma once
// Realtime tick jitter (how late each tick started against its deadline).
#include <algorithm>
#include <cstddef>
#include <vector>

namespace relact::internal {

class TickStatistics {
 public:
  void record(double lateSeconds) { samples_.push_back(lateSeconds); }
  std::size_t count() const { return samples_.size(); }
  /// q in [0, 1]; 0 with no samples.
  double quantile(double q) const {
    if (samples_.empty()) return 0.0;
    std::vector<double> s = samples_;
    std::size_t i = std::min(s.size() - 1, static_cast<std::size_t>(q * (s.size() - 1) + 0.5));
    std::nth_element(s.begin(), s.begin() + i, s.end());
    return s[i];
  }
  double max() const { return samples_.empty() ? 0.0 : *std::max_element(samples_.begin(), samples_.end()); }

 private:
  std::vector<double> samples_;
};

}  // namespace relact::internal
