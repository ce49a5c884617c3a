#include "cli/Commands.h"

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "cli/RecordOption.h"
#include "cli/ActivityInputCheck.h"
#include "cli/ScenarioOptions.h"
#include "cli/ShellTimelineFilter.h"
#include "common/InputError.h"
#include "core/EventLog.h"
#include "core/Kernel.h"
#include "relational/FactParser.h"

namespace relact::internal {
namespace fs = std::filesystem;

namespace {

constexpr int kExitGoal = 0;
constexpr int kExitFailed = 1;
constexpr int kExitInvalid = 2;
constexpr int kExitInterrupted = 130;

Kernel* g_kernel = nullptr;

extern "C" void onInterrupt(int) {
  if (g_kernel) g_kernel->requestInterrupt();
}

extern "C" void onHangup(int) {
  if (g_kernel) g_kernel->requestReloadAll();
}

void installInterruptHandler(Kernel& kernel) {
  g_kernel = &kernel;
  struct sigaction action {};
  action.sa_handler = onInterrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  action.sa_handler = onHangup;
  sigaction(SIGHUP, &action, nullptr);
}

void writeFinalState(const std::string& path, const std::vector<std::string>& facts) {
  std::ofstream out(path);
  if (!out) throw InputError(path, 0, 0, "cannot open the final-state file for writing");
  for (const std::string& f : facts) out << f << "\n";
}

/// The folder an output file goes to exists afterwards, as --out's does: `--events
/// build/out/e.jsonl` works in a fresh clone.
void createParentFolder(const std::string& file) {
  const fs::path parent = fs::path(file).parent_path();
  std::error_code ignored;  // a folder that cannot be made is reported when the file is opened
  if (!parent.empty()) fs::create_directories(parent, ignored);
}

int exitCodeFor(const RunResult& r) {
  switch (r.outcome) {
    case RunOutcome::Goal:
    case RunOutcome::Quiescent:
      return kExitGoal;
    case RunOutcome::Interrupted:
      return kExitInterrupted;
    default:
      return kExitFailed;
  }
}

}  // namespace

int runCommand(const CommandLine& cl) {
  return reportingErrors([&] {
    Scenario scenario = scenarioWithOverrides(cl);
    KernelOptions options = kernelOptions(cl);
    fs::create_directories(options.outputDir);
    Kernel* running = nullptr;
    // A second Ctrl+C while a plugin's step hangs: the watchdog thread ends the run without the
    // stuck kernel thread (the events are flushed line by line already).
    options.emergencyExit = [&cl, &running] {
      if (cl.has("final-state")) writeFinalState(cl.value("final-state"), running->facts());
      std::fflush(stdout);
      // The watchdog's second Ctrl+C (exit 130), or a fatal signal in process (128 + signal).
      std::fprintf(stderr, "relact: %s\n", emergencyExitReason().message.c_str());
      std::_Exit(emergencyExitReason().exitCode);
    };
    Kernel kernel(options);
    running = &kernel;
    std::unique_ptr<JsonEventLog> events;
    for (const char* file : {"events", "final-state"})
      if (cl.has(file)) createParentFolder(cl.value(file));
    if (cl.has("events")) events = std::make_unique<JsonEventLog>(cl.value("events"));
    bool quiet = cl.hasSwitch("quiet");
    TimelineFilter timeline;
    addTimelinePatterns(timeline, cl.values("hide"), cl.values("show"));
    kernel.addListener([&](const FactEvent& e) {
      if (events) events->write(e);
      if (quiet) return;
      if (timeline.empty() || !timeline.hidden(parseFact(e.fact, "event")))
        printTimelineLine(stdout, e);
    });
    std::unique_ptr<KernelRecorder> recorder = recorderFor(cl, kernel, options.outputDir);
    installInterruptHandler(kernel);
    kernel.load(scenario);
    RunResult result = kernel.run(scenario.kernel.timeout);
    if (cl.has("final-state")) writeFinalState(cl.value("final-state"), kernel.facts());
    kernel.shutdown();
    if (recorder) recorder->finish();
    g_kernel = nullptr;
    std::fprintf(stderr, "relact: %s: %s (t = %.3f s)\n", toString(result.outcome),
                 result.reason.c_str(), result.time);
    return exitCodeFor(result);
  });
}

int checkCommand(const CommandLine& cl) {
  return reportingErrors([&] {
    Scenario scenario = loadScenario(scenarioArgument(cl));
    KernelOptions options = kernelOptions(cl);
    options.logStream = nullptr;
    Kernel kernel(options);
    kernel.load(scenario);
    for (const PluginError& e : kernel.pluginRefusals())
      std::fprintf(stderr, "relact: %s\n", e.what());
    if (!kernel.pluginRefusals().empty()) return kExitInvalid;
    // The files the activities will read first: their own message names the file and line,
    // which configuring the activity would only repeat less precisely.
    const std::vector<std::string> inputProblems =
        checkActivityInputs(scenario, options.outputDir, kernel.world());
    for (const std::string& problem : inputProblems)
      std::fprintf(stderr, "relact: %s\n", problem.c_str());
    if (!inputProblems.empty()) return kExitInvalid;
    for (const std::string& w : kernel.scenarioWarnings())
      std::fprintf(stderr, "relact: warning: %s\n", w.c_str());
    // A bad fact or parameter (error) is invalid input; a missing file or a robot out of place
    // (fileerr, moveerr) may be what the scenario is about, so it is a warning.
    bool invalid = false;
    for (const std::string& f : kernel.configureInitialActivities()) {
      const bool error = f.rfind("(error ", 0) == 0;
      invalid = invalid || error;
      std::fprintf(stderr, "relact: %s%s: an initial activity does not start: %s\n",
                   error ? "" : "warning: ", scenario.file.c_str(), f.c_str());
    }
    if (invalid) return kExitInvalid;
    std::printf("%s: valid (%zu facts, %zu rules, %zu events)\n", scenario.file.c_str(),
                scenario.facts.size(), scenario.rules.size(), scenario.events.size());
    return kExitGoal;
  });
}

int pluginsCommand(const CommandLine& cl) {
  if (!cl.positional.empty()) throw UsageError("'plugins' takes no positional argument");
  KernelOptions options = kernelOptions(cl);
  Kernel kernel(options);
  kernel.logger().setStream(nullptr);
  Scenario empty;
  kernel.load(empty);
  for (const ActivityType& t : kernel.plugins().types())
    std::printf("%-20s %s\n", t.name.c_str(), t.file.c_str());
  for (const PluginError& e : kernel.pluginRefusals())
    std::fprintf(stderr, "refused: %s\n", e.what());
  return kernel.pluginRefusals().empty() ? kExitGoal : kExitInvalid;
}

}  // namespace relact::internal
