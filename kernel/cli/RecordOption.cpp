#include "cli/RecordOption.h"

#include <filesystem>

namespace relact::internal {

std::string recordingPath(const CommandLine& cl) {
  if (cl.hasSwitch("no-record")) {
    if (cl.has("record")) throw UsageError("--record and --no-record contradict each other");
    return "";
  }
  if (cl.has("record")) return cl.value("record");
  if (cl.has("out")) return (std::filesystem::path(cl.value("out")) / "run.mcap").string();
  return "";
}

std::unique_ptr<KernelRecorder> recorderFor(const CommandLine& cl, Kernel& kernel,
                                            const std::string& outputDir) {
  std::string path = recordingPath(cl);
  if (path.empty()) return nullptr;
  std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  return std::make_unique<KernelRecorder>(kernel, path, outputDir);
}

}  // namespace relact::internal
