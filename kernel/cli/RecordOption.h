#pragma once
// `--record FILE.mcap` / `--no-record` of relact run (docs/viewer.md): where the run is recorded.
#include <memory>
#include <string>

#include "cli/CommandLine.h"
#include "core/KernelRecorder.h"

namespace relact::internal {

/// --record FILE; else OUT/run.mcap when --out is given; "" with --no-record or neither.
std::string recordingPath(const CommandLine& cl);
/// A recorder attached to kernel, or nullptr when the run is not recorded.
std::unique_ptr<KernelRecorder> recorderFor(const CommandLine& cl, Kernel& kernel,
                                            const std::string& outputDir);

}  // namespace relact::internal
