#include "cli/ShellCommand.h"

#include <cstdio>
#include <filesystem>
#include <memory>

#include "cli/ScenarioOptions.h"
#include "cli/ShellOutput.h"
#include "cli/ShellScenarioWatch.h"
#include "cli/ShellSession.h"
#include "cli/ShellTimelineFilter.h"
#include "common/InputError.h"
#include "core/EventLog.h"
#include "core/Kernel.h"
#include "relational/FactParser.h"

namespace relact::internal {

namespace {

/// A person types in wall-clock time and leaves when done: realtime unless --clock says
/// otherwise, no timeout unless --timeout sets one.
void adaptForShell(const CommandLine& cl, Scenario& scenario) {
  if (!cl.has("clock")) scenario.kernel.clock = ClockMode::Realtime;
  if (!cl.has("timeout")) scenario.kernel.timeout = 0.0;
}

}  // namespace

int shellCommand(const CommandLine& cl) {
  return reportingErrors([&] {
    Scenario scenario = scenarioWithOverrides(cl);
    adaptForShell(cl, scenario);
    ScenarioWatch watch(scenario);
    KernelOptions options = kernelOptions(cl);
    options.logStream = nullptr;  // log lines go through the shell's output queue
    std::filesystem::create_directories(options.outputDir);
    WakePipe wake;
    ShellOutput output(wake);
    std::unique_ptr<JsonEventLog> events;
    if (cl.has("events")) events = std::make_unique<JsonEventLog>(cl.value("events"));
    Kernel kernel(options);
    kernel.logger().setSink([&output](const std::string& line) { output.post(stderr, line); });
    TimelineFilter filter;
    kernel.addListener([&](const FactEvent& e) {
      if (events) events->write(e);
      const Fact fact = parseFact(e.fact, "kernel event");  // the kernel's own text: valid
      if (!filter.hidden(fact)) output.post(stdout, timelineLine(e));
      if (auto notice = watch.noticeFor(e, fact)) output.post(stdout, *notice);
    });
    kernel.load(scenario);
    ShellSession session(kernel, output, wake, filter, scenario.kernel.timeout);
    return session.run();
  });
}

}  // namespace relact::internal
