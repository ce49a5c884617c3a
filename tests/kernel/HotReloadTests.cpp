// Hot reload (SPEC §5, issue 6): a new build takes over the same facts; a broken build leaves
// the old one running; a changed file is picked up once it is complete; a worker that ignores
// the stop request neither crashes nor blocks the kernel; 1000 reloads leave nothing behind.
#include <doctest/doctest.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include "Subprocess.h"
#include "core/Kernel.h"
#include "core/WallClock.h"

using namespace relact::internal;
namespace fs = std::filesystem;

namespace {

fs::path freshDir(const std::string& name) {
  static int counter = 0;
  fs::path dir = fs::temp_directory_path() / ("relact-reload-" + std::to_string(getpid()) + "-" +
                                              name + "-" + std::to_string(counter++));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void install(const std::string& build, const fs::path& target) {
  fs::copy_file(build, target, fs::copy_options::overwrite_existing);
}

/// A kernel running Versioned.so from its own folder, which the test may overwrite.
struct ReloadRig {
  fs::path dir;
  fs::path plugin;
  Kernel kernel;

  ReloadRig(const std::string& name, const std::string& yaml, KernelOptions options = {})
      : dir(freshDir(name)), plugin(dir / "Versioned.so"), kernel(withPlugin(options, plugin)) {
    install(VERSIONED_V1, plugin);
    fs::path scenario = dir / "scenario.yaml";
    std::ofstream(scenario) << yaml;
    kernel.load(loadScenario(scenario.string()));
  }
  ~ReloadRig() {
    kernel.shutdown();
    fs::remove_all(dir);
  }

  static KernelOptions withPlugin(KernelOptions o, const fs::path& plugin) {
    o.loadBundledPlugins = false;
    o.pluginFiles = {plugin.string()};
    o.logStream = nullptr;
    return o;
  }

  /// Ticks until pred holds (false after wallSeconds of trying).
  template <class Pred>
  bool tickUntil(Pred pred, double wallTimeout = 10.0) {
    double end = wallSeconds() + wallTimeout;
    while (!pred()) {
      if (wallSeconds() > end) return false;
      kernel.tick();
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    return true;
  }
  bool reload(const std::string& name) {
    std::uint64_t before = kernel.reloads();
    kernel.requestReload(name);
    return tickUntil([&] { return kernel.reloads() > before && !kernel.reloadPending(); });
  }
  bool settleReload() {
    return tickUntil([&] { return !kernel.reloadPending(); });
  }
  std::string built(const std::string& args) {
    auto facts = kernel.query("(built " + args + ")");
    return facts.empty() ? "" : facts.front();
  }
  std::string loadedCopy(const std::string& type) {
    for (const ActivityType& t : kernel.pluginTypes())
      if (t.name == type) return t.library->loadedCopy();
    return "";
  }
};

const char* kTwoInstances =
    "kernel: { rate_hz: 100 }\n"
    "facts: ['(Versioned a)', '(Versioned b){ gain=2 }', '(unrelated x){ v=1 }']\n";

std::set<std::string> tuplesOf(const std::vector<std::string>& facts) {
  std::set<std::string> out;
  for (const std::string& f : facts) out.insert(f.substr(0, f.find(')') + 1));
  return out;
}

bool includes(const std::set<std::string>& all, const std::set<std::string>& part) {
  return std::includes(all.begin(), all.end(), part.begin(), part.end());
}

long residentKiB() {
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  statm >> size >> resident;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

std::size_t filesIn(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
}

}  // namespace

TEST_CASE("reload: the new build takes over the very same facts; no fact is lost") {
  ReloadRig rig("swap", kTwoInstances);
  rig.kernel.tick();
  CHECK(rig.built("Versioned a") == "(built Versioned a){ build=1 }");
  auto before = tuplesOf(rig.kernel.facts());
  std::string oldCopy = rig.loadedCopy("Versioned");
  REQUIRE(isMappedIntoProcess(oldCopy));

  install(VERSIONED_V2, rig.plugin);
  REQUIRE(rig.reload("Versioned"));
  rig.kernel.tick();
  CHECK(rig.built("Versioned a") == "(built Versioned a){ build=2 }");
  CHECK(rig.built("Versioned b") == "(built Versioned b){ build=2 }");
  CHECK(rig.kernel.isTrue("(running Versioned a)"));
  CHECK(rig.kernel.query("(Versioned b)").front() == "(Versioned b){ gain=2 }");
  CHECK(includes(tuplesOf(rig.kernel.facts()), before));
  CHECK_FALSE(isMappedIntoProcess(oldCopy));
  CHECK_FALSE(fs::exists(oldCopy));
}

TEST_CASE("reload: by type name, by file stem, and an unknown name gives an error fact") {
  ReloadRig rig("names", kTwoInstances);
  rig.kernel.tick();
  CHECK(rig.reload("VersionedWorker"));  // another type of the same file
  CHECK(rig.reload("Versioned"));        // the file's stem and a type
  CHECK(rig.reload(rig.plugin.string()));
  CHECK(rig.kernel.reloads() == 3);
  rig.kernel.requestReload("Nonexistent");
  rig.settleReload();
  rig.kernel.tick();
  auto errors = rig.kernel.query("(error plugin Nonexistent)");
  REQUIRE(errors.size() == 1);
  CHECK(errors.front().find("no loaded plugin provides 'Nonexistent'") != std::string::npos);
  CHECK(rig.kernel.isTrue("(running Versioned a)"));
}

TEST_CASE("reload: a build that fails to load leaves the old one running, with an error fact") {
  ReloadRig rig("broken", kTwoInstances);
  rig.kernel.tick();
  std::string oldCopy = rig.loadedCopy("Versioned");
  {
    std::ifstream in(VERSIONED_V2, std::ios::binary);
    std::string half(4096, '\0');
    in.read(half.data(), static_cast<std::streamsize>(half.size()));
    std::ofstream(rig.plugin, std::ios::binary | std::ios::trunc) << half;  // a truncated ELF
  }
  rig.kernel.requestReload("Versioned");
  REQUIRE(rig.settleReload());
  rig.kernel.tick();
  CHECK(rig.kernel.reloads() == 0);
  auto errors = rig.kernel.query("(error plugin Versioned)");
  REQUIRE(errors.size() == 1);
  CHECK(errors.front().find("msg=") != std::string::npos);
  CHECK(rig.kernel.isTrue("(running Versioned a)"));
  CHECK(rig.built("Versioned a") == "(built Versioned a){ build=1 }");
  CHECK(rig.loadedCopy("Versioned") == oldCopy);
  CHECK(isMappedIntoProcess(oldCopy));

  install(VERSIONED_V2, rig.plugin);  // the fixed build clears the error
  REQUIRE(rig.reload("Versioned"));
  rig.kernel.tick();
  CHECK(rig.kernel.query("(error plugin Versioned)").empty());
  CHECK(rig.built("Versioned a") == "(built Versioned a){ build=2 }");
}

TEST_CASE("reload: a build that drops a type with live instances is refused") {
  ReloadRig rig("droptype", kTwoInstances);
  rig.kernel.tick();
  install(TEST_ACTIVITIES, rig.plugin);  // provides Counter etc., no Versioned
  rig.kernel.requestReload("Versioned");
  REQUIRE(rig.settleReload());
  rig.kernel.tick();
  auto errors = rig.kernel.query("(error plugin Versioned)");
  REQUIRE(errors.size() == 1);
  CHECK(errors.front().find("no longer provides activity type 'Versioned'") != std::string::npos);
  CHECK(rig.kernel.isTrue("(running Versioned a)"));
}

TEST_CASE("reload: a changed plugin file is reloaded once it has been quiet for the debounce") {
  KernelOptions options;
  options.watchPlugins = true;
  options.reloadDebounce = 0.25;
  ReloadRig rig("watch", kTwoInstances, options);
  rig.kernel.tick();
  {
    // Written in two halves with a pause shorter than the debounce, as a slow linker would.
    std::ifstream in(VERSIONED_V2, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream out(rig.plugin, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
    out.flush();
    std::this_thread::sleep_for(std::chrono::milliseconds(80));
    out.write(bytes.data() + bytes.size() / 2,
              static_cast<std::streamsize>(bytes.size() - bytes.size() / 2));
  }
  REQUIRE(rig.tickUntil([&] { return rig.kernel.reloads() == 1; }));
  rig.settleReload();
  rig.kernel.tick();
  CHECK(rig.kernel.query("(error plugin Versioned)").empty());  // the half file was never loaded
  CHECK(rig.built("Versioned a") == "(built Versioned a){ build=2 }");
  CHECK(rig.kernel.reloads() == 1);
}

TEST_CASE("reload: a plugin new to the run is loaded when it appears; waiting facts start") {
  fs::path dir = freshDir("newplugin");
  std::ofstream(dir / "scenario.yaml") << "kernel: { rate_hz: 100 }\nfacts: ['(Versioned a)']\n";
  KernelOptions options;
  options.loadBundledPlugins = false;
  options.pluginFolders = {dir.string()};
  options.watchPlugins = true;
  options.reloadDebounce = 0.1;
  options.logStream = nullptr;
  Kernel kernel(options);
  kernel.load(loadScenario((dir / "scenario.yaml").string()));
  kernel.tick();
  CHECK_FALSE(kernel.isTrue("(running Versioned a)"));  // no plugin provides Versioned yet
  install(VERSIONED_V1, dir / "Versioned.so");
  double end = wallSeconds() + 10;
  while (!kernel.isTrue("(running Versioned a)") && wallSeconds() < end) {
    kernel.tick();
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  CHECK(kernel.isTrue("(running Versioned a)"));
  CHECK(kernel.query("(built Versioned a)") ==
        std::vector<std::string>{"(built Versioned a){ build=1 }"});
  kernel.shutdown();
  fs::remove_all(dir);
}

TEST_CASE("reload: a worker that ignores the stop request is marked ERROR; unload is deferred") {
  KernelOptions options;
  options.workerStopTimeout = 0.2;
  ReloadRig rig("stuck",
                "kernel: { rate_hz: 100, clock: realtime }\n"
                "facts: ['(VersionedWorker w){ hang=1.5 }', '(Versioned a)']\n",
                options);
  REQUIRE(rig.tickUntil([&] { return !rig.built("VersionedWorker w").empty(); }));
  std::string oldCopy = rig.loadedCopy("VersionedWorker");
  install(VERSIONED_V2, rig.plugin);
  std::uint64_t ticksBefore = rig.kernel.ticks();
  REQUIRE(rig.reload("Versioned"));
  REQUIRE(rig.kernel.isTrue("(error VersionedWorker w)"));
  // The kernel went on ticking while the worker hung (0.2 s at 100 Hz), and the other activity
  // runs the new build.
  CHECK(rig.kernel.ticks() > ticksBefore + 10);
  CHECK(rig.built("Versioned a") == "(built Versioned a){ build=2 }");
  CHECK(rig.kernel.query("(error VersionedWorker w)").front().find("did not stop") !=
        std::string::npos);
  CHECK(isMappedIntoProcess(oldCopy));  // its code still runs on the worker

  rig.kernel.addFact("(VersionedWorker w)!");
  REQUIRE(rig.tickUntil([&] { return !isMappedIntoProcess(oldCopy); }, 5));
  CHECK(rig.kernel.query("(error VersionedWorker w)").empty());
}

TEST_CASE("reload: a worker that stops is joined and its activity restarts in the new build") {
  ReloadRig rig("worker", "kernel: { rate_hz: 100 }\nfacts: ['(VersionedWorker w)']\n");
  REQUIRE(rig.tickUntil([&] { return !rig.built("VersionedWorker w").empty(); }));
  install(VERSIONED_V2, rig.plugin);
  REQUIRE(rig.reload("VersionedWorker"));
  REQUIRE(rig.tickUntil(
      [&] { return rig.built("VersionedWorker w") == "(built VersionedWorker w){ build=2 }"; }));
  CHECK(rig.kernel.isTrue("(running VersionedWorker w)"));
}

TEST_CASE("reload: 1000 reloads in one process leave no old copy, no growth, every fact") {
  // worker_wait 0: the lockstep clock does not wait for the worker each time it restarts.
  std::string yaml =
      "kernel: { rate_hz: 100, worker_wait: 0 }\nfacts: ['(Versioned a)', '(Versioned b)', "
      "'(VersionedWorker w)'";
  for (int i = 0; i < 100; ++i)
    yaml += ", '(payload " + std::to_string(i) + "){ v=" + std::to_string(i) + " }'";
  yaml += "]\n";
  KernelOptions options;
  options.cacheDir = (freshDir("cache") / "plugins").string();
  ReloadRig rig("thousand", yaml, options);
  REQUIRE(rig.tickUntil([&] { return !rig.built("VersionedWorker w").empty(); }));
  auto before = tuplesOf(rig.kernel.facts());
  std::set<std::string> copies;
  long residentAfterWarmUp = 0;
  for (int i = 0; i < 1000; ++i) {
    install(i % 2 ? VERSIONED_V1 : VERSIONED_V2, rig.plugin);
    copies.insert(rig.loadedCopy("Versioned"));
    REQUIRE(rig.reload("Versioned"));
    if (i == 99) residentAfterWarmUp = residentKiB();
  }
  rig.kernel.tick();
  long growth = residentKiB() - residentAfterWarmUp;
  MESSAGE("resident memory after 100 reloads: " << residentAfterWarmUp
                                                << " KiB; growth over the "
                                                   "next 900: "
                                                << growth << " KiB");
#if defined(__SANITIZE_THREAD__) || defined(__SANITIZE_ADDRESS__)
  MESSAGE("the resident-memory check is off under a sanitizer (it keeps state per loaded module)");
#else
  CHECK(growth < 2048);
#endif
  CHECK(copies.size() == 1000);
  std::size_t stillMapped = 0;
  for (const std::string& copy : copies) stillMapped += isMappedIntoProcess(copy) ? 1 : 0;
  CHECK(stillMapped == 0);
  CHECK(filesIn(options.cacheDir) == 1);  // only the live build's copy
  CHECK(includes(tuplesOf(rig.kernel.facts()), before));
  CHECK(rig.built("Versioned a") == "(built Versioned a){ build=1 }");  // the 1000th is V1
  CHECK(rig.kernel.isTrue("(running VersionedWorker w)"));
  fs::remove_all(fs::path(options.cacheDir).parent_path());
}

TEST_CASE("SIGHUP makes `relact run` reload every plugin; the run goes on") {
  using namespace relact::test;
  fs::path dir = freshDir("sighup");
  install(VERSIONED_V1, dir / "Versioned.so");
  fs::path scenario = dir / "scenario.yaml";
  std::ofstream(scenario) << "kernel: { rate_hz: 100, clock: realtime, timeout: 60 }\n"
                             "facts: ['(Versioned a)']\ngoal: '(never)'\n";
  std::string events = (dir / "events.jsonl").string();
  Subprocess p({RELACT_BINARY, "run", scenario.string(), "--plugin-path", dir.string(), "--events",
                events, "--quiet", "--no-watch"});
  REQUIRE(waitForText(events, "(running Versioned a)", 20));
  install(VERSIONED_V2, dir / "Versioned.so");
  p.signal(SIGHUP);
  CHECK(waitForText(events, "(built Versioned a){ build=2 }", 20));
  CHECK(p.running());
  p.signal(SIGINT);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // two signals at once coalesce
  p.signal(SIGINT);
  ProcessResult r = p.wait(30);
  CHECK(r.exitCode == 130);
  CHECK(r.err.find("SIGHUP: reloading every plugin") != std::string::npos);
  fs::remove_all(dir);
}
