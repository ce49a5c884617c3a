// Realtime runs (docs/realtime.md): the kernel.realtime keys, the jitter statistics, the
// (tick_lateness) fact and the summary line, SCHED_FIFO when permitted and a warning when not.
// Nothing here asserts how late a tick was: only what is reported, and that it is reported.
#include <doctest/doctest.h>
#include <fcntl.h>
#include <sched.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "common/InputError.h"
#include "core/Kernel.h"
#include "core/RealtimeScheduling.h"
#include "core/Scenario.h"
#include "core/TickStatistics.h"

using namespace relact::internal;
namespace fs = std::filesystem;

namespace {

std::string temp(const std::string& name) {
  return (fs::temp_directory_path() / ("relact-realtime-" + std::to_string(getpid()) + "-" + name))
      .string();
}

std::string writeTemp(const std::string& name, const std::string& text) {
  std::string file = temp(name);
  std::ofstream(file) << text;
  return file;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Scenario scenarioOf(const std::string& yaml) {
  std::string file = writeTemp("scenario.yaml", yaml);
  Scenario s = loadScenario(file);
  fs::remove(file);
  return s;
}

std::string errorOf(const std::string& yaml) {
  try {
    scenarioOf(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::vector<std::string>& lines, const std::string& part) {
  return std::any_of(lines.begin(), lines.end(),
                     [&](const std::string& l) { return l.find(part) != std::string::npos; });
}

/// A kernel without plugins whose log lines are collected.
struct LoggedKernel {
  explicit LoggedKernel(const std::string& yaml) : kernel(options()) {
    kernel.logger().setSink([this](const std::string& line) { log.push_back(line); });
    kernel.load(scenarioOf(yaml));
  }
  static KernelOptions options() {
    KernelOptions o;
    o.loadBundledPlugins = false;
    o.logStream = nullptr;
    return o;
  }
  std::vector<std::string> log;
  Kernel kernel;
};

int policyOf(pid_t thread) {
  return sched_getscheduler(thread) & ~SCHED_RESET_ON_FORK;
}

}  // namespace

TEST_CASE("kernel.realtime: the defaults, a map of settings, false, and bad values") {
  RealtimeSettings d = scenarioOf("kernel: { clock: realtime }\n").kernel.realtime;
  CHECK(d.priority == 80);
  CHECK(d.lockMemory);
  CHECK(d.spinSeconds == doctest::Approx(200e-6));
  CHECK(d.cpuLatencyUs == -1);

  RealtimeSettings m = scenarioOf(
                           "kernel: { realtime: { priority: 10, lock_memory: false, spin_us: 50, "
                           "cpu_latency_us: 0 } }\n")
                           .kernel.realtime;
  CHECK(m.priority == 10);
  CHECK_FALSE(m.lockMemory);
  CHECK(m.spinSeconds == doctest::Approx(50e-6));
  CHECK(m.cpuLatencyUs == 0);

  RealtimeSettings off = scenarioOf("kernel: { realtime: false }\n").kernel.realtime;
  CHECK(off.priority == 0);
  CHECK_FALSE(off.lockMemory);
  CHECK(off.spinSeconds == 0);

  CHECK(errorOf("kernel: { realtime: { priority: 120 } }\n")
            .find("kernel.realtime.priority must be an integer in [0, 99]") != std::string::npos);
  CHECK(errorOf("kernel: { realtime: { spin_us: -5 } }\n").find("kernel.realtime.spin_us") !=
        std::string::npos);
  CHECK(errorOf("kernel: { realtime: { cpu_latency_us: -1 } }\n")
            .find("kernel.realtime.cpu_latency_us") != std::string::npos);
  CHECK(errorOf("kernel: { realtime: { prio: 5 } }\n").find("unknown key 'prio'") !=
        std::string::npos);
}

TEST_CASE("docs/realtime.md: the settings example loads and shows the defaults") {
  std::string doc = readFile(std::string(SOURCE_DIR) + "/docs/realtime.md");
  const std::string open = "```yaml\nkernel:\n";
  auto begin = doc.find(open);
  REQUIRE(begin != std::string::npos);
  begin += 8;  // past "```yaml\n"
  auto end = doc.find("```", begin);
  REQUIRE(end != std::string::npos);
  Scenario s = scenarioOf(doc.substr(begin, end - begin));
  CHECK(s.kernel.clock == ClockMode::Realtime);
  const RealtimeSettings defaults;
  CHECK(s.kernel.realtime.priority == defaults.priority);
  CHECK(s.kernel.realtime.lockMemory == defaults.lockMemory);
  CHECK(s.kernel.realtime.spinSeconds == doctest::Approx(defaults.spinSeconds));
}

TEST_CASE("tick statistics: quantiles to the microsecond, the exact max, overruns, recent max") {
  TickStatistics s;
  s.setOverrunThreshold(0.010);
  CHECK(s.quantile(0.5) == 0);
  for (int i = 1; i <= 100; ++i) s.record(i * 1e-6);  // 1 .. 100 µs
  s.record(0.0123456);                                // 12.3 ms: a coarse bin, one overrun
  s.record(-1.0);                                     // early counts as on time
  CHECK(s.count() == 102);
  CHECK(s.quantile(0.5) == doctest::Approx(50.5e-6).epsilon(0.02));
  CHECK(s.quantile(0.99) == doctest::Approx(100.5e-6).epsilon(0.02));
  CHECK(s.quantile(1.0) == doctest::Approx(0.0123456));  // never above the exact max
  CHECK(s.max() == doctest::Approx(0.0123456));
  CHECK(s.overruns() == 1);
  CHECK(s.takeRecentMax() == doctest::Approx(0.0123456));
  s.record(2e-6);
  CHECK(s.takeRecentMax() == doctest::Approx(2e-6));
  CHECK(s.max() == doctest::Approx(0.0123456));
}

TEST_CASE("a realtime run reports (tick_lateness) every second and one line at the end") {
  // 1000 Hz: one second of kernel time is one second of wall time.
  LoggedKernel k("kernel: { rate_hz: 1000, clock: realtime, realtime: { spin_us: 20 } }\n");
  for (int i = 0; i < 999; ++i) k.kernel.tick();
  CHECK(k.kernel.query("(tick_lateness)").empty());
  k.kernel.tick();
  std::vector<std::string> facts = k.kernel.query("(tick_lateness)");
  REQUIRE(facts.size() == 1);
  for (const char* key : {"p50_ms=", "p99_ms=", "max_ms=", "recent_max_ms=", "overruns="})
    CHECK(facts[0].find(key) != std::string::npos);
  CHECK(facts[0].find("ticks=1000") != std::string::npos);
  for (int i = 0; i < 1000; ++i) k.kernel.tick();
  CHECK(k.kernel.query("(tick_lateness)").at(0).find("ticks=2000") != std::string::npos);
  // The first realtime tick says what it got: SCHED_FIFO, or why not.
  CHECK((contains(k.log, "realtime: SCHED_FIFO priority 80") || contains(k.log, "not permitted")));
  CHECK_FALSE(contains(k.log, "lateness p50"));
  k.kernel.shutdown();
  CHECK(contains(k.log, "realtime: 2000 ticks, lateness p50 "));
  CHECK(contains(k.log, " overruns"));
}

TEST_CASE("a lockstep run has no (tick_lateness) fact and no realtime line") {
  LoggedKernel k("kernel: { rate_hz: 1000 }\n");
  for (int i = 0; i < 2500; ++i) k.kernel.tick();
  CHECK(k.kernel.query("(tick_lateness)").empty());
  k.kernel.shutdown();
  CHECK_FALSE(contains(k.log, "realtime"));
  CHECK(policyOf(0) == SCHED_OTHER);
}

TEST_CASE("SCHED_FIFO for the ticking thread only, given back at the end; or a warning") {
  pid_t self = static_cast<pid_t>(gettid());
  REQUIRE(policyOf(self) == SCHED_OTHER);
  {
    RealtimeScheduling rt(RealtimeSettings{20, false, 0});
    if (rt.fifo()) {
      CHECK(policyOf(self) == SCHED_FIFO);
      sched_param p{};
      sched_getparam(0, &p);
      CHECK(p.sched_priority == 20);
      CHECK(rt.summary() == "SCHED_FIFO priority 20, memory not locked");
      int childPolicy = -1;  // activity workers started now run on the normal scheduler
      std::thread([&] { childPolicy = policyOf(0); }).join();
      CHECK(childPolicy == SCHED_OTHER);
      CHECK(rt.warnings().empty());
    } else {
      REQUIRE(rt.warnings().size() == 1);
      CHECK(rt.warnings()[0].find("SCHED_FIFO priority 20 not permitted") != std::string::npos);
      CHECK(policyOf(self) == SCHED_OTHER);
    }
  }
  CHECK(policyOf(self) == SCHED_OTHER);
  RealtimeScheduling none(RealtimeSettings{0, false, 0});
  CHECK_FALSE(none.fifo());
  CHECK(none.warnings().empty());
  CHECK(none.summary() == "normal scheduler, memory not locked");
}

namespace {

/// The machine-wide CPU wake-up latency limit in µs, as /dev/cpu_dma_latency reads; -1 if unknown.
int cpuLatencyLimit() {
  std::int32_t value = -1;
  std::ifstream in("/dev/cpu_dma_latency", std::ios::binary);
  if (!in.read(reinterpret_cast<char*>(&value), sizeof value)) return -1;
  return value;
}

}  // namespace

TEST_CASE("kernel.realtime.cpu_latency_us is held while the run lasts, or a warning") {
  const int before = cpuLatencyLimit();
  {
    RealtimeScheduling rt(RealtimeSettings{0, false, 0, 0});
    if (rt.cpuLatencyHeld()) {
      CHECK(cpuLatencyLimit() == 0);
      CHECK(rt.summary() == "normal scheduler, memory not locked, CPU wake-up latency held at 0 us");
      CHECK(rt.warnings().empty());
    } else {
      REQUIRE(rt.warnings().size() == 1);
      CHECK(rt.warnings()[0].find("CPU wake-up latency 0 us not held: /dev/cpu_dma_latency") !=
            std::string::npos);
      CHECK(rt.summary() == "normal scheduler, memory not locked");
    }
  }
  CHECK(cpuLatencyLimit() == before);  // the request ends with the run
  RealtimeScheduling untouched(RealtimeSettings{0, false, 0});
  CHECK_FALSE(untouched.cpuLatencyHeld());
}

namespace {

struct ChildRun {
  int exitCode = -1;
  std::string err;
  std::string out;
};

/// `relact run SCENARIO ARGS... --quiet`; `denied`: as a user without realtime permissions.
/// With `input`, `relact shell SCENARIO ARGS...` reading it, and its stdout in the result.
ChildRun runRelact(const std::string& scenario, std::vector<std::string> args, bool denied,
                   const std::string& input = "") {
  std::string err = temp("run.err"), out = temp("run.out"), in = writeTemp("run.in", input);
  std::vector<std::string> words = {RELACT_BINARY};
  if (input.empty())
    words.insert(words.end(), {"run", scenario, "--quiet"});
  else
    words.insert(words.end(), {"shell", scenario});
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    if (denied) {
      // What an unprivileged user has: no realtime priority, 64 KB of lockable memory, and (for
      // root) neither capability left in the bounding set, which execve then gives.
      rlimit none{0, 0}, small{64 * 1024, 64 * 1024};
      setrlimit(RLIMIT_RTPRIO, &none);
      setrlimit(RLIMIT_MEMLOCK, &small);
      prctl(PR_CAPBSET_DROP, 23 /* CAP_SYS_NICE */, 0, 0, 0);
      prctl(PR_CAPBSET_DROP, 14 /* CAP_IPC_LOCK */, 0, 0, 0);
    }
    int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int i = open(in.c_str(), O_RDONLY);
    dup2(e, 2);
    dup2(o, 1);
    dup2(i, 0);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ChildRun r{WIFEXITED(status) ? WEXITSTATUS(status) : -1, readFile(err), readFile(out)};
  for (const std::string& f : {err, out, in}) fs::remove(f);
  return r;
}

const char* kShortRealtimeRun =
    "kernel: { rate_hz: 100, clock: realtime, timeout: 5 }\n"
    "events: [{ at: 0.3, add: '(done)' }]\n"
    "goal: '(done)'\n";

}  // namespace

TEST_CASE("without CAP_SYS_NICE, RLIMIT_RTPRIO and RLIMIT_MEMLOCK a realtime run warns and runs") {
  std::string scenario = writeTemp("denied.yaml", kShortRealtimeRun);
  ChildRun r = runRelact(scenario, {}, true);
  INFO(r.err);
  CHECK(r.exitCode == 0);
  CHECK(r.err.find("warning kernel: realtime: SCHED_FIFO priority 80 not permitted (EPERM: "
                   "RLIMIT_RTPRIO is 0 and the process lacks CAP_SYS_NICE)") != std::string::npos);
  CHECK(r.err.find("warning kernel: realtime: memory not locked: RLIMIT_MEMLOCK is 64 KB and the "
                   "process lacks CAP_IPC_LOCK") != std::string::npos);
  CHECK(r.err.find("realtime: normal scheduler, memory not locked, busy wait 200 us") !=
        std::string::npos);
  CHECK(r.err.find("realtime: 30 ticks, lateness p50") != std::string::npos);
  CHECK(r.err.find("goal reached") != std::string::npos);
  fs::remove(scenario);
}

TEST_CASE("--realtime-priority 0 keeps the normal scheduler without a warning; bad values exit 2") {
  std::string scenario = writeTemp("priority.yaml", kShortRealtimeRun);
  ChildRun r = runRelact(scenario, {"--realtime-priority", "0"}, true);
  INFO(r.err);
  CHECK(r.exitCode == 0);
  CHECK(r.err.find("SCHED_FIFO") == std::string::npos);
  CHECK(r.err.find("realtime: normal scheduler") != std::string::npos);
  ChildRun bad = runRelact(scenario, {"--realtime-priority", "high"}, false);
  CHECK(bad.exitCode == 2);
  CHECK(bad.err.find("--realtime-priority must be an integer in [0, 99], not 'high'") !=
        std::string::npos);
  fs::remove(scenario);
}

TEST_CASE("relact shell starts with (tick_lateness) hidden from the timeline") {
  std::string scenario = writeTemp("shell.yaml", "kernel: { rate_hz: 100 }\n");
  ChildRun r = runRelact(scenario, {}, false, "hide\nquit\n");
  INFO(r.out, r.err);
  CHECK(r.out.find("hidden: (tick_lateness)") != std::string::npos);
  fs::remove(scenario);
}
