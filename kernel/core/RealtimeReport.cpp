#include "core/RealtimeReport.h"

#include <cmath>
#include <cstdio>

namespace relact::internal {
namespace {

/// Milliseconds to the microsecond: the histogram's resolution, and short to read.
double milliseconds(double seconds) {
  return std::round(seconds * 1e6) / 1e3;
}

}  // namespace

Fact tickLatenessFact(const TickStatistics& s, double recentMaxSeconds) {
  Fact fact;
  fact.symbols = {"tick_lateness"};
  fact.params.set("ticks", static_cast<double>(s.count()));
  fact.params.set("overruns", static_cast<double>(s.overruns()));
  fact.params.set("p50_ms", milliseconds(s.quantile(0.5)));
  fact.params.set("p99_ms", milliseconds(s.quantile(0.99)));
  fact.params.set("max_ms", milliseconds(s.max()));
  fact.params.set("recent_max_ms", milliseconds(recentMaxSeconds));
  return fact;
}

std::string tickLatenessSummary(const TickStatistics& s, const TickStatistics& work) {
  char line[300];
  std::snprintf(line, sizeof line,
                "realtime: %zu ticks, lateness p50 %.3f ms, p99 %.3f ms, max %.3f ms, %zu %s; "
                "tick work p99 %.3f ms, max %.3f ms",
                s.count(), s.quantile(0.5) * 1e3, s.quantile(0.99) * 1e3, s.max() * 1e3,
                s.overruns(), s.overruns() == 1 ? "overrun" : "overruns", work.quantile(0.99) * 1e3,
                work.max() * 1e3);
  return line;
}

}  // namespace relact::internal
