// The recorder's cost inside one process: the same lockstep scenario run with and without a
// KernelRecorder, alternated; wall time and the kernel thread's CPU time (which other processes
// on a loaded machine do not inflate) of load + run + shutdown, medians and their ratio.
// Usage: record_bench SCENARIO.yaml [PAIRS]
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/Kernel.h"
#include "core/KernelRecorder.h"

using namespace relact::internal;
namespace fs = std::filesystem;

namespace {

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + ts.tv_nsec * 1e-9;
}

double wallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Sample {
  double wall, cpu;
};

Sample runOnce(const Scenario& scenario, const fs::path& out, bool record) {
  KernelOptions options;
  options.outputDir = out.string();
  options.logStream = nullptr;
  double wall0 = wallSeconds(), cpu0 = threadCpuSeconds();
  {
    Kernel kernel(options);
    std::unique_ptr<KernelRecorder> recorder;
    if (record) recorder = std::make_unique<KernelRecorder>(kernel, (out / "run.mcap").string(), options.outputDir);
    kernel.load(scenario);
    kernel.run(scenario.kernel.timeout);
    kernel.shutdown();
    if (recorder) recorder->finish();
  }
  return {wallSeconds() - wall0, threadCpuSeconds() - cpu0};
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: record_bench SCENARIO.yaml [PAIRS]\n");
    return 2;
  }
  Scenario scenario = loadScenario(argv[1]);
  int pairs = argc > 2 ? std::stoi(argv[2]) : 9;
  fs::path out = fs::temp_directory_path() / ("relact-record-bench-" + std::to_string(getpid()));
  fs::create_directories(out);
  runOnce(scenario, out, false);  // warm-up
  std::vector<double> wallOff, wallOn, cpuOff, cpuOn;
  for (int i = 0; i < pairs; ++i) {
    for (bool record : {i % 2 == 0, i % 2 != 0}) {
      Sample s = runOnce(scenario, out, record);
      (record ? wallOn : wallOff).push_back(s.wall);
      (record ? cpuOn : cpuOff).push_back(s.cpu);
    }
  }
  std::printf("%-16s wall off %.4f s  on %.4f s  ratio %.3f | kernel-thread CPU off %.4f s  on %.4f s  ratio %.3f\n",
              fs::path(argv[1]).filename().c_str(), median(wallOff), median(wallOn),
              median(wallOn) / median(wallOff), median(cpuOff), median(cpuOn),
              median(cpuOn) / median(cpuOff));
  fs::remove_all(out);
  return 0;
}
