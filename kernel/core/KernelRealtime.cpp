// The kernel's realtime report (docs/realtime.md): the (tick_lateness) fact once per second of
// kernel time, and one summary line when the run ends.
#include <algorithm>
#include <cmath>

#include "core/Kernel.h"
#include "core/RealtimeReport.h"

namespace relact::internal {

void Kernel::reportTickLateness() {
  if (!clock_.realtime()) return;
  const auto ticksPerSecond = static_cast<std::uint64_t>(std::max(1.0, std::round(1.0 / dt())));
  if (ticks() % ticksPerSecond != 0) return;
  TickStatistics& statistics = clock_.statistics();
  state_.apply(tickLatenessFact(statistics, statistics.takeRecentMax()));
}

void Kernel::logTickLatenessSummary() {
  if (!clock_.realtime() || ticks() == 0 || latenessSummaryLogged_) return;
  latenessSummaryLogged_ = true;
  logger_.info("kernel", tickLatenessSummary(clock_.statistics(), clock_.workStatistics()));
}

}  // namespace relact::internal
