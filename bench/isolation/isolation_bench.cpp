// The cost of isolation, side by side in one run: per-tick cost of 1 and of 20 trivial (Noop)
// activities in process and in a relact-worker at 100 Hz (10 ms between ticks, so the worker
// sleeps between them as in a realtime run), the floor under that (a bare futex round trip to a
// forked process), a worker's start, and a crash's way to its fact.
// Usage: isolation_bench [--repeats N]
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "core/Kernel.h"
#include "isolation/SharedChannel.h"

using namespace relact::internal;

namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

std::unique_ptr<Kernel> makeKernel(bool isolated) {
  KernelOptions o;
  o.loadBundledPlugins = false;
  o.pluginFiles = {NOOP_PLUGIN};
  if (access(FAULTY_PLUGIN, R_OK) == 0) o.pluginFiles.push_back(FAULTY_PLUGIN);
  o.logStream = nullptr;
  o.isolateAll = isolated;
  auto k = std::make_unique<Kernel>(o);
  Scenario s;
  s.kernel.rateHz = 100;
  s.kernel.clock = ClockMode::Lockstep;
  s.kernel.stepBudget = 1.0;  // nothing to log here
  k->load(s);
  return k;
}

/// Median microseconds of one tick with `activities` Noop instances, the ticks 10 ms apart.
double tickMicros(bool isolated, int activities, int ticks) {
  auto k = makeKernel(isolated);
  for (int i = 0; i < activities; ++i) k->addFact("(Noop n" + std::to_string(i) + ")");
  k->tick();
  std::vector<double> samples;
  for (int i = 0; i < ticks; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    double start = now();
    k->tick();
    samples.push_back((now() - start) * 1e6);
  }
  return median(samples);
}

/// The floor under any worker process: median microseconds of a bare futex round trip to a
/// forked child (no kernel, no plugin, no message), 10 ms apart like the ticks.
double bareRoundTripMicros(int trips) {
  struct Words {
    std::atomic<std::uint32_t> posted{0};
    alignas(64) std::atomic<std::uint32_t> answered{0};
  };
  void* memory =
      mmap(nullptr, sizeof(Words), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  auto* words = new (memory) Words();
  pid_t child = fork();
  if (child == 0) {
    for (std::uint32_t done = 0; done != 0xffffffffu;) {
      futexWaitChange(words->posted, done, 0, 1.0);
      done = words->posted.load();
      words->answered.store(done);
      futexWake(words->answered);
    }
    _exit(0);
  }
  std::vector<double> samples;
  for (std::uint32_t i = 1; i <= static_cast<std::uint32_t>(trips); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    double start = now();
    words->posted.store(i);
    futexWake(words->posted);
    while (words->answered.load() != i) futexWaitChange(words->answered, i - 1, 0, 1.0);
    samples.push_back((now() - start) * 1e6);
  }
  words->posted.store(0xffffffffu);
  futexWake(words->posted);
  waitpid(child, nullptr, 0);
  munmap(memory, sizeof(Words));
  return median(samples);
}

/// Milliseconds of the tick that starts the first Noop (in process: the instance; isolated:
/// also the worker process, its plugin and its world).
double startMillis(bool isolated) {
  auto k = makeKernel(isolated);
  k->tick();
  k->addFact("(Noop first)");
  double start = now();
  k->tick();
  return (now() - start) * 1e3;
}

struct CrashTiming {
  double tickMillis = 0;  ///< the tick in which the worker crashed
  int ticksToFact = -1;   ///< ticks after that tick until the error fact holds
};

/// A step that segfaults (worker:false) or a worker thread that does (worker:true).
CrashTiming crash(bool worker) {
  auto k = makeKernel(true);
  // A first instance starts the worker process, so that the timed tick does not include that.
  k->addFact(worker ? "(FaultyWorker warm)" : "(Faulty warm)");
  k->tick();
  k->addFact(worker ? "(FaultyWorker f){ fault=\"segv\" }" : "(Faulty f){ fault=\"segv\" after=3 }");
  const std::string error = worker ? "(error FaultyWorker f)" : "(error Faulty f)";
  // The step crashes in its 4th step: 3 ticks before the timed one. The worker thread crashes
  // as soon as it starts, which is in the timed tick.
  for (int i = 0; i < (worker ? 0 : 3); ++i) k->tick();
  CrashTiming t;
  double start = now();
  k->tick();
  t.tickMillis = (now() - start) * 1e3;
  for (int ticks = 0; ticks < 100; ++ticks) {
    if (k->isTrue(error)) {
      t.ticksToFact = ticks;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    k->tick();
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = 5;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--repeats") == 0) repeats = std::atoi(argv[i + 1]);
  const int ticks = 200;
  std::printf("isolation benchmark: medians of %d alternating runs, %d ticks each, 100 Hz\n",
              repeats, ticks);
  for (int n : {0, 1, 20}) {
    std::vector<double> local, isolated;
    for (int r = 0; r < repeats; ++r) {
      local.push_back(tickMicros(false, n, ticks));
      isolated.push_back(tickMicros(true, n, ticks));
    }
    double a = median(local), b = median(isolated);
    std::printf("  %2d Noop: tick %8.1f us in process, %8.1f us isolated", n, a, b);
    if (n > 0) std::printf("  -> %.1f us per isolated activity per tick", (b - a) / n);
    std::printf("\n");
  }
  std::vector<double> bare;
  for (int r = 0; r < repeats; ++r) bare.push_back(bareRoundTripMicros(ticks));
  std::printf("  the floor: a bare futex round trip to a forked process, 10 ms apart: %.1f us\n",
              median(bare));
  std::vector<double> startLocal, startIsolated;
  for (int r = 0; r < repeats; ++r) {
    startLocal.push_back(startMillis(false));
    startIsolated.push_back(startMillis(true));
  }
  std::printf("  first activity's tick: %.2f ms in process, %.2f ms isolated (a worker starts)\n",
              median(startLocal), median(startIsolated));
  if (access(FAULTY_PLUGIN, R_OK) != 0) {
    std::printf("  crash timings skipped: %s not built (RELACT_BUILD_TESTS=OFF)\n", FAULTY_PLUGIN);
    return 0;
  }
  for (bool worker : {false, true}) {
    std::vector<double> tickMs, toFact;
    for (int r = 0; r < repeats; ++r) {
      CrashTiming t = crash(worker);
      tickMs.push_back(t.tickMillis);
      toFact.push_back(t.ticksToFact);
    }
    std::printf("  crash %s: that tick took %.2f ms; the error fact after %.0f more ticks (median)\n",
                worker ? "on a worker thread" : "in a step        ", median(tickMs),
                median(toFact));
  }
  return 0;
}
