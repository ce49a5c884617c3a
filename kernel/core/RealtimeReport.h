#pragma once
// The jitter of a realtime run as a strategy reads it, the fact
//   (tick_lateness){ ticks=6000 overruns=0 p50_ms=0.012 p99_ms=0.05 max_ms=0.4 recent_max_ms=0.1 }
// (updated once per second of kernel time), and as the one line logged when the run ends.
#include <string>

#include "core/TickStatistics.h"
#include "relational/Fact.h"

namespace relact::internal {

/// recentMaxSeconds: the largest lateness since the previous fact.
Fact tickLatenessFact(const TickStatistics& statistics, double recentMaxSeconds);
/// "realtime: 6000 ticks, lateness p50 0.012 ms, p99 0.050 ms, max 0.400 ms, 0 overruns; tick
/// work p99 0.003 ms, max 0.300 ms" (work: how long each tick's own work took)
std::string tickLatenessSummary(const TickStatistics& lateness, const TickStatistics& work);

}  // namespace relact::internal
