#pragma once
#include "cli/CommandLine.h"

namespace relact::internal {

/// relact replay FILE.mcap [--at T] [--json]: the facts and joint positions at time T.
int replayCommand(const CommandLine& cl);

}  // namespace relact::internal
