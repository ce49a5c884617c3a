#pragma once
#include "cli/CommandLine.h"

namespace relact::internal {

/// relact view FILE.mcap [--port N]; relact view --live SCENARIO.yaml [run flags] [--port N]:
/// serves the viewer page on 127.0.0.1 and prints its URL (docs/viewer.md).
int viewCommand(const CommandLine& cl);

}  // namespace relact::internal
