#pragma once
// What `relact run` and `relact shell` share: the scenario argument with the command line's
// overrides, and the kernel options the flags set.
#include <functional>
#include <string>

#include "cli/CommandLine.h"
#include "core/Kernel.h"

namespace relact::internal {

/// The one positional SCENARIO.yaml; UsageError otherwise.
std::string scenarioArgument(const CommandLine& cl);
/// loadScenario of it with --clock and --timeout applied. Throws InputError or UsageError.
Scenario scenarioWithOverrides(const CommandLine& cl);
/// --plugin-path (repeatable), --out, --no-watch, --isolate (repeatable) and --isolate-all.
KernelOptions kernelOptions(const CommandLine& cl);
/// Runs a command's body and returns its exit code: an InputError is printed and gives 2, any
/// other exception is printed and gives 1 (a UsageError goes on to main, which prints the usage).
int reportingErrors(const std::function<int()>& body);

}  // namespace relact::internal
