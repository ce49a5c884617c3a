// The cost of isolation, side by side in one run: per-tick cost of 1 and of 20 trivial (Noop)
// activities in process and in a relact-worker at 100 Hz (10 ms between ticks, so the worker
// sleeps between them as in a realtime run), the floor under that (a bare futex round trip to a
// forked process), a worker's start, and a crash's way to its fact.
// Usage: isolation_bench [--repeats N] [--spin-us US]   (--spin-us: the fast path's kernel.worker_spin_us)
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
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

/// How an activity runs: in the kernel's process, isolated with futex wake-ups only, or
/// isolated with the fast path (kernel.worker_spin_us at its default).
enum class Mode { InProcess, Futex, FastPath };

/// --spin-us N: the fast path's kernel.worker_spin_us (default: the key's default).
double g_fastPathSpinUs = KernelSettings{}.workerSpinUs;

std::unique_ptr<Kernel> makeKernel(Mode mode) {
  const bool isolated = mode != Mode::InProcess;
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
  s.kernel.workerSpinUs = mode == Mode::Futex ? 0 : g_fastPathSpinUs;
  k->load(s);
  return k;
}

/// CPU seconds the children of this process (the worker processes) have run so far.
double childrenCpuSeconds() {
  double total = 0;
  const std::string self = std::to_string(getpid());
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    std::string pid = entry.path().filename();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string line;
    std::getline(stat, line);
    auto close = line.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream fields(line.substr(close + 2));
    std::string state, parent;
    fields >> state >> parent;
    if (parent != self) continue;
    std::ifstream schedstat(entry.path() / "schedstat");
    double ns = 0;
    schedstat >> ns;  // first field: nanoseconds on a CPU
    total += ns * 1e-9;
  }
  return total;
}

struct TickCost {
  double micros = 0;              ///< median tick
  double childCpuPerSecond = 0;  ///< CPU seconds the worker processes used per wall second
};

/// Median microseconds of one tick with `activities` Noop instances, the ticks `pause` apart
/// (0: back to back, as lockstep runs when nothing waits).
TickCost tickCost(Mode mode, int activities, int ticks, std::chrono::microseconds pause) {
  auto k = makeKernel(mode);
  for (int i = 0; i < activities; ++i) k->addFact("(Noop n" + std::to_string(i) + ")");
  for (int i = 0; i < 10; ++i) k->tick();  // the worker learns the period
  std::vector<double> samples;
  const double cpuBefore = childrenCpuSeconds();
  const double wallBefore = now();
  for (int i = 0; i < ticks; ++i) {
    if (pause.count() > 0) std::this_thread::sleep_for(pause);
    double start = now();
    k->tick();
    samples.push_back((now() - start) * 1e6);
  }
  TickCost cost;
  cost.childCpuPerSecond = (childrenCpuSeconds() - cpuBefore) / (now() - wallBefore);
  cost.micros = median(samples);
  return cost;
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
double startMillis(Mode mode) {
  auto k = makeKernel(mode);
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
  auto k = makeKernel(Mode::FastPath);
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
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--repeats") == 0) repeats = std::atoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--spin-us") == 0) g_fastPathSpinUs = std::atof(argv[i + 1]);
  }
  const int ticks = 200;
  std::printf("isolation benchmark: medians of %d alternating runs, %d ticks each\n", repeats,
              ticks);
  std::printf("  (isolated: futex = kernel.worker_spin_us 0; fast path = %.0f us%s;\n"
              "   the fast path needs 2 CPUs: pinned to one it is the futex)\n",
              g_fastPathSpinUs,
              g_fastPathSpinUs == KernelSettings{}.workerSpinUs ? ", its default" : "");
  struct Row {
    int activities;
    std::chrono::microseconds pause;
  };
  for (Row row : {Row{0, std::chrono::milliseconds(10)}, Row{1, std::chrono::milliseconds(10)},
                  Row{20, std::chrono::milliseconds(10)}, Row{1, std::chrono::microseconds(0)}}) {
    const int n = row.activities;
    std::vector<double> local, futex, fast, futexCpu, fastCpu;
    for (int r = 0; r < repeats; ++r) {
      local.push_back(tickCost(Mode::InProcess, n, ticks, row.pause).micros);
      TickCost f = tickCost(Mode::Futex, n, ticks, row.pause);
      TickCost p = tickCost(Mode::FastPath, n, ticks, row.pause);
      futex.push_back(f.micros);
      futexCpu.push_back(f.childCpuPerSecond);
      fast.push_back(p.micros);
      fastCpu.push_back(p.childCpuPerSecond);
    }
    double a = median(local), b = median(futex), c = median(fast);
    std::printf("  %2d Noop, %s: tick %6.1f us in process, isolated %6.1f us futex, %6.1f us "
                "fast path\n", n, row.pause.count() ? "100 Hz      " : "back to back", a, b, c);
    if (n > 0)
      std::printf("      per isolated activity per tick: futex %5.1f us, fast path %5.1f us "
                  "(%.1fx); worker CPU %4.1f%% vs %4.1f%% of a core\n",
                  (b - a) / n, (c - a) / n, (b - a) / std::max(c - a, 0.01),
                  100 * median(futexCpu), 100 * median(fastCpu));
  }
  std::vector<double> bare;
  for (int r = 0; r < repeats; ++r) bare.push_back(bareRoundTripMicros(ticks));
  std::printf("  the floor: a bare futex round trip to a forked process, 10 ms apart: %.1f us\n",
              median(bare));
  std::vector<double> startLocal, startIsolated;
  for (int r = 0; r < repeats; ++r) {
    startLocal.push_back(startMillis(Mode::InProcess));
    startIsolated.push_back(startMillis(Mode::FastPath));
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
