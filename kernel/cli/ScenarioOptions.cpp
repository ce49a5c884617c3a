#include "cli/ScenarioOptions.h"

#include <cstdio>
#include <cstdlib>

#include "common/InputError.h"

namespace relact::internal {

std::string scenarioArgument(const CommandLine& cl) {
  if (cl.positional.size() != 1)
    throw UsageError("'" + cl.command + "' needs exactly one SCENARIO.yaml");
  return cl.positional.front();
}

Scenario scenarioWithOverrides(const CommandLine& cl) {
  Scenario s = loadScenario(scenarioArgument(cl));
  if (cl.has("clock")) {
    std::string c = cl.value("clock");
    if (c == "lockstep")
      s.kernel.clock = ClockMode::Lockstep;
    else if (c == "realtime")
      s.kernel.clock = ClockMode::Realtime;
    else
      throw UsageError("--clock must be realtime or lockstep, not '" + c + "'");
  }
  if (cl.has("timeout")) {
    try {
      s.kernel.timeout = std::stod(cl.value("timeout"));
    } catch (const std::exception&) {
      throw UsageError("--timeout needs a number of seconds, not '" + cl.value("timeout") + "'");
    }
  }
  if (cl.has("realtime-priority")) {
    const std::string p = cl.value("realtime-priority");
    char* end = nullptr;
    const long priority = std::strtol(p.c_str(), &end, 10);
    if (p.empty() || *end || priority < 0 || priority > 99)
      throw UsageError("--realtime-priority must be an integer in [0, 99], not '" + p + "'");
    s.kernel.realtime.priority = static_cast<int>(priority);
  }
  return s;
}

KernelOptions kernelOptions(const CommandLine& cl) {
  KernelOptions o;
  o.pluginFolders = cl.values("plugin-path");
  o.outputDir = cl.value("out", ".");
  o.watchPlugins = !cl.hasSwitch("no-watch");
  o.isolate = cl.values("isolate");
  o.isolateAll = cl.hasSwitch("isolate-all");
  return o;
}

int reportingErrors(const std::function<int()>& body) {
  try {
    return body();
  } catch (const InputError& e) {
    std::fprintf(stderr, "relact: %s\n", e.what());
    return 2;
  } catch (const UsageError&) {
    throw;
  } catch (const std::exception& e) {
    // Whatever was not foreseen still ends with a message and an exit code, not an abort.
    std::fprintf(stderr, "relact: unexpected error: %s\n", e.what());
    return 1;
  }
}

}  // namespace relact::internal
