#pragma once
// `relact shell SCENARIO.yaml`: the kernel runs in realtime while the user types facts.
#include "cli/CommandLine.h"

namespace relact::internal {

int shellCommand(const CommandLine& cl);

}  // namespace relact::internal
