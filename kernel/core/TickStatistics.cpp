#include "core/TickStatistics.h"

#include <algorithm>
#include <cmath>

namespace relact::internal {
namespace {

constexpr std::size_t kFineBins = 10000;   // 1 µs each, 0 .. 10 ms
constexpr std::size_t kCoarseBins = 9990;  // 1 ms each, 10 ms .. 10 s (the last takes the rest)
constexpr double kFine = 1e-6;
constexpr double kCoarse = 1e-3;

std::size_t binOf(double seconds) {
  if (seconds < kFineBins * kFine) return static_cast<std::size_t>(seconds / kFine);
  const auto coarse = static_cast<std::size_t>((seconds - kFineBins * kFine) / kCoarse);
  return kFineBins + std::min(coarse, kCoarseBins - 1);
}

double middleOf(std::size_t bin) {
  if (bin < kFineBins) return (static_cast<double>(bin) + 0.5) * kFine;
  return kFineBins * kFine + (static_cast<double>(bin - kFineBins) + 0.5) * kCoarse;
}

}  // namespace

TickStatistics::TickStatistics() : bins_(kFineBins + kCoarseBins, 0) {}

void TickStatistics::record(double lateSeconds) {
  const double late = std::isfinite(lateSeconds) ? std::max(0.0, lateSeconds) : 0.0;
  ++bins_[binOf(late)];
  ++count_;
  max_ = std::max(max_, late);
  recentMax_ = std::max(recentMax_, late);
  if (overrunSeconds_ > 0 && late >= overrunSeconds_) ++overruns_;
}

double TickStatistics::quantile(double q) const {
  if (count_ == 0) return 0.0;
  // The sample at rank round(q * (n - 1)), as for a sorted list of the samples.
  const auto rank = static_cast<std::size_t>(std::clamp(q, 0.0, 1.0) * (count_ - 1) + 0.5);
  std::size_t seen = 0;
  for (std::size_t bin = 0; bin < bins_.size(); ++bin) {
    seen += bins_[bin];
    if (seen > rank) return std::min(middleOf(bin), max_);
  }
  return max_;
}

double TickStatistics::takeRecentMax() {
  const double m = recentMax_;
  recentMax_ = 0.0;
  return m;
}

}  // namespace relact::internal
