// What a developer waits for in an edit-compile-run loop: how long the spinner pauses when a
// plugin with 10 live instances is reloaded (the build is loaded off the spinner thread and
// swapped at a tick boundary), and what loading a plugin costs next to a bare Boost.DLL load.
#include <unistd.h>

#include <algorithm>
#include <boost/dll/shared_library.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "core/Kernel.h"
#include "core/WallClock.h"

using namespace relact::internal;
namespace fs = std::filesystem;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

fs::path scratch() {
  fs::path dir = fs::temp_directory_path() / ("relact-reload-bench-" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir;
}

/// Copy to a fresh path, dlopen, dlclose: the least a reload-safe loader can do.
double bareLoadUnload(const fs::path& dir, int i) {
  double t0 = wallSeconds();
  fs::path copy = dir / ("bare-" + std::to_string(i) + ".so");
  fs::copy_file(NOOP_PLUGIN, copy, fs::copy_options::overwrite_existing);
  {
    boost::dll::shared_library lib(
        copy.string(), boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  }
  fs::remove(copy);
  return wallSeconds() - t0;
}

/// dlopen and dlclose of the file in place (what the issue quotes as about 0.1 ms).
double inPlaceLoadUnload() {
  double t0 = wallSeconds();
  {
    boost::dll::shared_library lib(
        NOOP_PLUGIN, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  }
  return wallSeconds() - t0;
}

/// relact's load: read the factory section, copy, dlopen, check the ABI, and unload.
double pluginLoadUnload(const PluginLoader& loader) {
  double t0 = wallSeconds();
  loader.prepare(NOOP_PLUGIN).reset();
  return wallSeconds() - t0;
}

struct PauseSample {
  double swapTick;   ///< the tick in which the new build took over
  double worstTick;  ///< the longest tick between request and swap
};

/// `idle` > 0: sleep that long between ticks, as a realtime kernel does at its rate, so that the
/// reloader's work (load, unload) runs between ticks as it does in a real session; 0: ticks back
/// to back, so on one core every bit of the reloader's work lands inside some tick.
PauseSample reloadOnce(Kernel& kernel, double idle) {
  std::uint64_t before = kernel.reloads();
  kernel.requestReload("Noop");
  PauseSample s{0.0, 0.0};
  while (kernel.reloads() == before || kernel.reloadPending()) {
    if (idle > 0) std::this_thread::sleep_for(std::chrono::duration<double>(idle));
    double t0 = wallSeconds();
    kernel.tick();
    double d = wallSeconds() - t0;
    s.worstTick = std::max(s.worstTick, d);
    if (kernel.reloads() > before && s.swapTick == 0.0) s.swapTick = d;
  }
  return s;
}

/// The baseline: the same 10 instances destroyed and recreated in one tick, without a reload.
double restartTick(Kernel& kernel) {
  for (int i = 0; i < 10; ++i) kernel.addFact("(Noop n" + std::to_string(i) + ")!");
  kernel.tick();
  for (int i = 0; i < 10; ++i) kernel.addFact("(Noop n" + std::to_string(i) + ")");
  double t0 = wallSeconds();
  kernel.tick();
  return wallSeconds() - t0;
}

std::vector<double> plainTicks(Kernel& kernel, int n, double idle = 0.0) {
  std::vector<double> out;
  for (int i = 0; i < n; ++i) {
    if (idle > 0) std::this_thread::sleep_for(std::chrono::duration<double>(idle));
    double t0 = wallSeconds();
    kernel.tick();
    out.push_back(wallSeconds() - t0);
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  fs::path dir = scratch();
  fs::path scenario = dir / "ten.yaml";
  {
    std::ofstream out(scenario);
    out << "kernel: { rate_hz: 100 }\nfacts: [";
    for (int i = 0; i < 10; ++i) out << (i ? ", " : "") << "'(Noop n" << i << ")'";
    out << "]\n";
  }
  KernelOptions options;
  options.loadBundledPlugins = false;
  options.pluginFiles = {NOOP_PLUGIN};
  options.logStream = nullptr;
  Kernel kernel(options);
  kernel.load(loadScenario(scenario.string()));
  plainTicks(kernel, 1000);  // warm up

  std::vector<double> inPlace, bare, ours, tick, pacedTick, restart, swap, worst, pacedSwap,
      pacedWorst;
  for (int r = 0; r < repeats; ++r) {
    for (int i = 0; i < 40; ++i) {  // alternate A and B
      inPlace.push_back(inPlaceLoadUnload());
      bare.push_back(bareLoadUnload(dir, i));
      ours.push_back(pluginLoadUnload(kernel.plugins()));
    }
    for (double d : plainTicks(kernel, 200)) tick.push_back(d);
    for (double d : plainTicks(kernel, 50, 0.01)) pacedTick.push_back(d);
    for (int i = 0; i < 20; ++i) {
      restart.push_back(restartTick(kernel));
      PauseSample s = reloadOnce(kernel, 0.0);
      swap.push_back(s.swapTick);
      worst.push_back(s.worstTick);
      PauseSample paced = reloadOnce(kernel, 0.01);
      pacedSwap.push_back(paced.swapTick);
      pacedWorst.push_back(paced.worstTick);
    }
  }
  std::printf("10 live instances, %zu reloads, %zu loads\n", swap.size(), ours.size());
  std::printf("plain tick (median):                 %8.1f us\n", 1e6 * median(tick));
  std::printf("tick that starts 10 instances (med): %8.1f us   (baseline)\n",
              1e6 * median(restart));
  std::printf("paced at 100 Hz, as in a realtime run:\n");
  std::printf("  plain tick (median):               %8.1f us   (baseline)\n",
              1e6 * median(pacedTick));
  std::printf("  tick that swaps the build (median):%8.1f us   max %8.1f us\n",
              1e6 * median(pacedSwap), 1e6 * *std::max_element(pacedSwap.begin(), pacedSwap.end()));
  std::printf("  longest tick while reloading (med):%8.1f us   max %8.1f us\n",
              1e6 * median(pacedWorst),
              1e6 * *std::max_element(pacedWorst.begin(), pacedWorst.end()));
  std::printf("ticks back to back (the reloader's work lands in ticks):\n");
  std::printf("  tick that swaps the build (median):%8.1f us   max %8.1f us\n", 1e6 * median(swap),
              1e6 * *std::max_element(swap.begin(), swap.end()));
  std::printf("  longest tick while reloading (med):%8.1f us   max %8.1f us\n", 1e6 * median(worst),
              1e6 * *std::max_element(worst.begin(), worst.end()));
  std::printf("bare Boost.DLL load+unload in place:  %8.1f us\n", 1e6 * median(inPlace));
  std::printf("bare Boost.DLL copy+load+unload:     %8.1f us\n", 1e6 * median(bare));
  std::printf("relact plugin load+unload:           %8.1f us   (%.2fx the bare load)\n",
              1e6 * median(ours), median(ours) / median(bare));
  kernel.shutdown();
  fs::remove_all(dir);
  return 0;
}
