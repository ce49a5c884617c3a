#pragma once
// What `relact run` and `relact shell` share: the scenario argument with the command line's
// overrides, and the kernel options the flags set.
#include <string>

#include "cli/CommandLine.h"
#include "core/Kernel.h"

namespace relact::internal {

/// The one positional SCENARIO.yaml; UsageError otherwise.
std::string scenarioArgument(const CommandLine& cl);
/// loadScenario of it with --clock and --timeout applied. Throws InputError or UsageError.
Scenario scenarioWithOverrides(const CommandLine& cl);
/// --plugin-path (repeatable), --out and --no-watch.
KernelOptions kernelOptions(const CommandLine& cl);

}  // namespace relact::internal
