#include "cli/ShellCommand.h"

#include <termios.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>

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

/// What a second Ctrl+C does while a plugin's step never returns (the watchdog thread calls it;
/// the kernel and the editor threads are not to be waited for): the lines the shell has not
/// printed yet go out, the terminal gets back the settings it had before the line editor, and
/// the process ends with 130, as `relact run` does. The events file is flushed line by line.
std::function<void()> emergencyExit(ShellOutput& output) {
  std::optional<termios> terminal;
  termios settings;
  if (isatty(STDIN_FILENO) && tcgetattr(STDIN_FILENO, &settings) == 0) terminal = settings;
  return [&output, terminal] {
    std::fputs("\n", stdout);  // the prompt line may hold a half-typed line
    for (const ShellLine& line : output.take())
      std::fprintf(line.stream, "%s\n", line.text.c_str());
    if (terminal) tcsetattr(STDIN_FILENO, TCSANOW, &*terminal);
    std::fflush(stdout);
    std::fprintf(stderr, "relact: interrupted: interrupted twice while a plugin was stuck\n");
    std::_Exit(130);
  };
}

}  // namespace

int shellCommand(const CommandLine& cl) {
  return reportingErrors([&] {
    Scenario scenario = scenarioWithOverrides(cl);
    adaptForShell(cl, scenario);
    KernelOptions options = kernelOptions(cl);
    options.logStream = nullptr;  // log lines go through the shell's output queue
    std::filesystem::create_directories(options.outputDir);
    WakePipe wake;
    ShellOutput output(wake);
    options.emergencyExit = emergencyExit(output);
    std::unique_ptr<JsonEventLog> events;
    if (cl.has("events")) events = std::make_unique<JsonEventLog>(cl.value("events"));
    Kernel kernel(options);
    kernel.logger().setSink([&output](const std::string& line) { output.post(stderr, line); });
    TimelineFilter filter;
    // The realtime jitter report changes every second: it would flood what the user reads
    // (`show (tick_lateness)` prints it; docs/realtime.md).
    filter.hide(parseFact("(tick_lateness)", "shell"));
    kernel.addListener([&](const FactEvent& e) {
      if (events) events->write(e);
      const Fact fact = parseFact(e.fact, "kernel event");  // the kernel's own text: valid
      if (!filter.hidden(fact)) output.post(stdout, timelineLine(e));
    });
    kernel.monitor().addSightingListener(
        [&output](const Sighting& s) { output.post(stdout, sightingNotice(s)); });
    kernel.load(scenario);
    ShellSession session(kernel, output, wake, filter, scenario.kernel.timeout);
    return session.run();
  });
}

}  // namespace relact::internal
