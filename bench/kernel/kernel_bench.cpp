// Kernel overhead: tick cost with 100 trivial activities in lockstep against an empty kernel in
// the same run, activity start+stop cycles per second, and the realtime tick jitter of 100
// activities at 100 Hz in several modes, alternating (docs/realtime.md).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "core/Kernel.h"
#include "core/RealtimeScheduling.h"
#include "core/WallClock.h"

using namespace relact::internal;

namespace {

const char* kUsage =
    "usage: kernel_bench [--repeats N] [--jitter-seconds S] [--jitter-repeats N]\n"
    "                    [--jitter-modes off,fifo,spin,on,poll,floor (on:US, spin:US)] [--priority P] "
    "[--spin-us US]\n"
    "                    [--jitter-only]\n"
    "  modes: off = normal scheduler, sleep only; fifo = SCHED_FIFO + locked memory, sleep only;\n"
    "         spin = normal scheduler, busy wait; on = SCHED_FIFO + locked memory + busy wait;\n"
    "         floor = no kernel: the longest stall of a FIFO busy wait in each period\n";

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// The median; of an even count, the mean of the two middle values.
double middle(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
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

struct JitterMode {
  std::string name;
  RealtimeSettings realtime;
};

/// off: the normal scheduler and a plain sleep; fifo: SCHED_FIFO and locked memory; spin: the
/// busy wait alone; on: both (the default of a realtime run).
std::vector<JitterMode> jitterModes(const std::string& list, int priority, double spinUs) {
  std::vector<JitterMode> modes;
  std::size_t begin = 0;
  while (begin <= list.size()) {
    std::size_t end = std::min(list.find(',', begin), list.size());
    std::string name = list.substr(begin, end - begin);
    begin = end + 1;
    double modeSpinUs = spinUs;  // "on:1000": this mode busy-waits 1000 µs
    if (std::size_t colon = name.find(':'); colon != std::string::npos) {
      modeSpinUs = std::atof(name.c_str() + colon + 1);
      name = name.substr(0, colon);
    }
    const bool poll = name == "poll";  // "on", and idle CPUs poll (cpu_latency_us: 0)
    bool fifo = name == "fifo" || name == "on" || name == "floor" || poll;
    bool spin = name == "spin" || name == "on" || poll;
    if (!fifo && !spin && name != "off") {
      std::fprintf(stderr,
                   "kernel_bench: unknown jitter mode '%s' (off, fifo, spin, on, poll, floor)\n",
                   name.c_str());
      std::exit(2);
    }
    modes.push_back(
        {spin && modeSpinUs != spinUs ? name + ":" + std::to_string(int(modeSpinUs)) : name,
         RealtimeSettings{fifo ? priority : 0, fifo, spin ? modeSpinUs * 1e-6 : 0, poll ? 0 : -1}});
  }
  return modes;
}

double loadAverage() {
  double load = 0;
  if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = 0;
    std::fclose(f);
  }
  return load;
}

double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec + t.tv_nsec * 1e-9;
}

struct JitterRun {
  double p50, p99, max, cpu, load, workMax;
  std::size_t overruns;
};

/// What no wait can beat: in every 10 ms period the thread busy-waits 5 ms at the same FIFO
/// priority (half a core: below the 95 % that Linux grants realtime tasks) and records the
/// longest stretch in which it did not run (interrupts, the hypervisor). In microseconds.
JitterRun machineFloor(double seconds, const JitterMode& mode) {
  RealtimeScheduling scheduling(mode.realtime);
  for (const std::string& w : scheduling.warnings()) std::fprintf(stderr, "%s\n", w.c_str());
  TickStatistics gaps;
  const std::int64_t period = 10000000, window = 5000000;
  const int periods = static_cast<int>(seconds * 100);
  double loadBefore = loadAverage(), wall = now(), cpu = threadCpuSeconds();
  const std::int64_t start = monotonicNanoseconds() + period;
  for (int i = 0; i < periods; ++i) {
    const std::int64_t from = start + i * period;
    timespec until{static_cast<time_t>(from / 1000000000), static_cast<long>(from % 1000000000)};
    clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &until, nullptr);
    std::int64_t last = monotonicNanoseconds(), longest = 0;
    for (std::int64_t t = last; t < from + window; t = monotonicNanoseconds()) {
      longest = std::max(longest, t - last);
      last = t;
    }
    gaps.record(static_cast<double>(longest) * 1e-9);
  }
  cpu = (threadCpuSeconds() - cpu) / (now() - wall);
  return {gaps.quantile(0.5) * 1e6,
          gaps.quantile(0.99) * 1e6,
          gaps.max() * 1e6,
          cpu * 100,
          (loadBefore + loadAverage()) / 2,
          0,
          0};
}

/// One realtime run of 100 Noop activities at 100 Hz; lateness in microseconds.
JitterRun jitter(double seconds, const JitterMode& mode) {
  if (mode.name == "floor") return machineFloor(seconds, mode);
  KernelOptions o;
  o.loadBundledPlugins = false;
  o.pluginFiles = {NOOP_PLUGIN};
  o.logStream = stderr;  // what the run got (SCHED_FIFO or why not), its summary line
  Kernel k(o);
  Scenario s;
  s.kernel.rateHz = 100;
  s.kernel.clock = ClockMode::Realtime;
  s.kernel.realtime = mode.realtime;
  k.load(s);
  for (int i = 0; i < 100; ++i) k.addFact("(Noop n" + std::to_string(i) + ")");
  int ticks = static_cast<int>(seconds * 100);
  double loadBefore = loadAverage(), wall = now(), cpu = threadCpuSeconds();
  for (int i = 0; i < ticks; ++i) k.tick();
  cpu = (threadCpuSeconds() - cpu) / (now() - wall);
  const TickStatistics& st = k.tickStatistics();
  return {st.quantile(0.5) * 1e6,
          st.quantile(0.99) * 1e6,
          st.max() * 1e6,
          cpu * 100,
          (loadBefore + loadAverage()) / 2,
          k.tickWorkStatistics().max() * 1e6,
          st.overruns()};
}

void printJitter(const char* label, const std::string& mode, const JitterRun& r) {
  std::printf(
      "%-7s %-8s p50 %8.1f us  p99 %8.1f us  max %8.1f us  overruns %zu  CPU %5.1f %%  "
      "load %.1f  (tick work max %.1f us)\n",
      label, mode.c_str(), r.p50, r.p99, r.max, r.overruns, r.cpu, r.load, r.workMax);
  std::fflush(stdout);
}

void jitterRuns(double seconds, int repeats, const std::vector<JitterMode>& modes) {
  std::printf(
      "realtime jitter: 100 Noop activities at 100 Hz, %.0f s (%d ticks) per run, modes "
      "alternating, %d runs each\n",
      seconds, static_cast<int>(seconds * 100), repeats);
  std::vector<std::vector<JitterRun>> runs(modes.size());
  for (int r = 0; r < repeats; ++r)
    for (std::size_t m = 0; m < modes.size(); ++m) {
      runs[m].push_back(jitter(seconds, modes[m]));
      printJitter(("run " + std::to_string(r + 1)).c_str(), modes[m].name, runs[m].back());
    }
  for (std::size_t m = 0; m < modes.size(); ++m) {
    auto pick = [&](auto field) {
      std::vector<double> v;
      for (const JitterRun& run : runs[m]) v.push_back(field(run));
      return middle(v);
    };
    JitterRun med{pick([](const JitterRun& x) { return x.p50; }),
                  pick([](const JitterRun& x) { return x.p99; }),
                  pick([](const JitterRun& x) { return x.max; }),
                  pick([](const JitterRun& x) { return x.cpu; }),
                  pick([](const JitterRun& x) { return x.load; }),
                  pick([](const JitterRun& x) { return x.workMax; }),
                  static_cast<std::size_t>(
                      pick([](const JitterRun& x) { return static_cast<double>(x.overruns); }))};
    printJitter("median", modes[m].name, med);
  }
}

void lockstepBenchmarks(int repeats) {
  std::vector<double> empty, hundred, cycles;
  for (int r = 0; r < repeats; ++r) {  // alternate A and B
    empty.push_back(tickMicros(0, 20000));
    hundred.push_back(tickMicros(100, 20000));
    cycles.push_back(startStopCyclesPerSecond(2000));
  }
  double e = median(empty), h = median(hundred);
  std::printf("lockstep tick, empty kernel:        %8.2f us  (%.0f ticks/s)\n", e, 1e6 / e);
  std::printf(
      "lockstep tick, 100 Noop activities: %8.2f us  (%.0f ticks/s); overhead %.2f us "
      "per tick, %.3f us per activity\n",
      h, 1e6 / h, h - e, (h - e) / 100);
  std::printf("activity start+stop cycles:         %8.0f per second\n", median(cycles));
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 5, jitterRepeats = 1, priority = RealtimeSettings{}.priority;
  double jitterSeconds = 60, spinUs = RealtimeSettings{}.spinSeconds * 1e6;
  std::string modes = "on";
  bool lockstep = true;
  for (int i = 1; i < argc; ++i) {
    const bool value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--jitter-only"))
      lockstep = false;
    else if (value && !std::strcmp(argv[i], "--repeats"))
      repeats = std::atoi(argv[++i]);
    else if (value && !std::strcmp(argv[i], "--jitter-seconds"))
      jitterSeconds = std::atof(argv[++i]);
    else if (value && !std::strcmp(argv[i], "--jitter-repeats"))
      jitterRepeats = std::atoi(argv[++i]);
    else if (value && !std::strcmp(argv[i], "--jitter-modes"))
      modes = argv[++i];
    else if (value && !std::strcmp(argv[i], "--priority"))
      priority = std::atoi(argv[++i]);
    else if (value && !std::strcmp(argv[i], "--spin-us"))
      spinUs = std::atof(argv[++i]);
    else {
      std::fprintf(stderr, "kernel_bench: unknown argument '%s'\n%s", argv[i], kUsage);
      return 2;
    }
  }
  if (lockstep) lockstepBenchmarks(repeats);
  if (jitterSeconds > 0)
    jitterRuns(jitterSeconds, std::max(1, jitterRepeats), jitterModes(modes, priority, spinUs));
  return 0;
}
