#include "cli/Commands.h"

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "cli/ActivityInputCheck.h"
#include "cli/ScenarioOptions.h"
#include "common/InputError.h"
#include "core/EventLog.h"
#include "core/Kernel.h"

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
    Kernel kernel(options);
    std::unique_ptr<JsonEventLog> events;
    if (cl.has("events")) events = std::make_unique<JsonEventLog>(cl.value("events"));
    bool quiet = cl.hasSwitch("quiet");
    kernel.addListener([&](const FactEvent& e) {
      if (events) events->write(e);
      if (!quiet) printTimelineLine(stdout, e);
    });
    installInterruptHandler(kernel);
    kernel.load(scenario);
    RunResult result = kernel.run(scenario.kernel.timeout);
    if (cl.has("final-state")) writeFinalState(cl.value("final-state"), kernel.facts());
    kernel.shutdown();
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
    const std::vector<std::string> inputProblems =
        checkActivityInputs(scenario, options.outputDir, kernel.world());
    for (const std::string& problem : inputProblems)
      std::fprintf(stderr, "relact: %s\n", problem.c_str());
    if (!inputProblems.empty()) return kExitInvalid;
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
