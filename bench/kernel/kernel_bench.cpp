// Kernel overhead (issue 3): tick cost with 100 trivial activities in lockstep against an empty
// kernel in the same run, realtime tick jitter, activity start+stop cycles per second.
// Usage: kernel_bench [--repeats N] [--jitter-seconds S]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "core/Kernel.h"

using namespace relact::internal;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

std::unique_ptr<Kernel> makeKernel(ClockMode clock) {
  KernelOptions o;
  o.loadBundledPlugins = false;
  o.pluginFiles = {NOOP_PLUGIN};
  o.logStream = nullptr;
  auto k = std::make_unique<Kernel>(o);
  Scenario s;
  s.kernel.rateHz = 100;
  s.kernel.clock = clock;
  k->load(s);
  return k;
}

/// Microseconds per tick with `activities` Noop instances.
double tickMicros(int activities, int ticks) {
  auto k = makeKernel(ClockMode::Lockstep);
  for (int i = 0; i < activities; ++i) k->addFact("(Noop n" + std::to_string(i) + ")");
  k->tick();
  double start = now();
  for (int i = 0; i < ticks; ++i) k->tick();
  return (now() - start) / ticks * 1e6;
}

double startStopCyclesPerSecond(int cycles) {
  auto k = makeKernel(ClockMode::Lockstep);
  double start = now();
  for (int i = 0; i < cycles; ++i) {
    k->addFact("(Noop x)");
    k->tick();
    k->addFact("(Noop x)!");
    k->tick();
  }
  double emptyTicks = tickMicros(0, 2 * cycles) * 2 * cycles * 1e-6;
  return cycles / std::max(1e-9, now() - start - emptyTicks);
}

void jitter(double seconds) {
  auto k = makeKernel(ClockMode::Realtime);
  for (int i = 0; i < 100; ++i) k->addFact("(Noop n" + std::to_string(i) + ")");
  int ticks = static_cast<int>(seconds * 100);
  for (int i = 0; i < ticks; ++i) k->tick();
  const TickStatistics& s = k->tickStatistics();
  std::printf("realtime jitter over %.0f s at 100 Hz, 100 activities (%zu ticks): p50 %.1f us, "
              "p99 %.1f us, max %.1f us\n",
              seconds, s.count(), s.quantile(0.5) * 1e6, s.quantile(0.99) * 1e6, s.max() * 1e6);
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 5;
  double jitterSeconds = 60;
  for (int i = 1; i + 1 < argc; ++i) {
    if (!std::strcmp(argv[i], "--repeats")) repeats = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--jitter-seconds")) jitterSeconds = std::atof(argv[++i]);
  }
  std::vector<double> empty, hundred, cycles;
  for (int r = 0; r < repeats; ++r) {  // alternate A and B
    empty.push_back(tickMicros(0, 20000));
    hundred.push_back(tickMicros(100, 20000));
    cycles.push_back(startStopCyclesPerSecond(2000));
  }
  double e = median(empty), h = median(hundred);
  std::printf("lockstep tick, empty kernel:        %8.2f us  (%.0f ticks/s)\n", e, 1e6 / e);
  std::printf("lockstep tick, 100 Noop activities: %8.2f us  (%.0f ticks/s); overhead %.2f us "
              "per tick, %.3f us per activity\n",
              h, 1e6 / h, h - e, (h - e) / 100);
  std::printf("activity start+stop cycles:         %8.0f per second\n", median(cycles));
  if (jitterSeconds > 0) jitter(jitterSeconds);
  return 0;
}
