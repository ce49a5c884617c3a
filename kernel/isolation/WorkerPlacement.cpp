#include "isolation/WorkerPlacement.h"

#include <dlfcn.h>
#include <sched.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

namespace relact::internal {
namespace fs = std::filesystem;

WorkerPlacement::WorkerPlacement(World* world, WorkerLimits limits)
    : world_(world), limits_(std::move(limits)) {}

WorkerPlacement::~WorkerPlacement() = default;

ActivityInstance* WorkerPlacement::create(const PlacedType& type, Outcome* out) {
  std::shared_ptr<WorkerProcess>& process = processes_[type.name];
  // A dead child, or one of an older build (hot reload) that no instance needs any more, gives
  // way to a fresh one; an older build's child with live instances stays for them.
  bool stale = process && (!process->alive() || process->pluginFile() != type.loadedFile);
  if (stale) process.reset();
  if (!process) {
    if (limits_.executable.empty()) {
      *out = {false, ERROR,
              "cannot isolate " + type.name +
                  ": relact-worker not found next to this program (set RELACT_WORKER)"};
      return nullptr;
    }
    try {
      WorkerLimits limits = limits_;
      limits.workerSpins = limits.spinMicros > 0 && spinningChildren() < spinningChildrenAllowed();
      process = std::make_shared<WorkerProcess>(type.name, type.loadedFile, world_, limits);
    } catch (const std::exception& e) {
      *out = {false, ERROR, std::string("cannot isolate ") + type.name + ": " + e.what()};
      return nullptr;
    }
  }
  auto* instance = new RemoteInstance(process, type.name, out);
  if (out->ok) return instance;
  instance->destroy();
  return nullptr;
}

std::string WorkerPlacement::processFault(ActivityInstance& instance) {
  return static_cast<RemoteInstance&>(instance).processFault();
}

void WorkerPlacement::announceTick() {
  for (const auto& [name, process] : processes_)
    if (process) process->announceTick();
}

int WorkerPlacement::spinningChildren() const {
  int n = 0;
  for (const auto& [name, process] : processes_)
    if (process && process->limits().workerSpins && process->alive()) ++n;
  return n;
}

int WorkerPlacement::spinningChildrenAllowed() {
  // One CPU stays free of busy-waiting children, for the kernel (and whatever else runs).
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) != 0) return 0;
  return CPU_COUNT(&set) - 1;
}

std::shared_ptr<WorkerProcess> WorkerPlacement::process(const std::string& typeName) const {
  auto it = processes_.find(typeName);
  return it == processes_.end() ? nullptr : it->second;
}

std::string findWorkerExecutable() {
  const char* env = std::getenv("RELACT_WORKER");
  if (env && *env) return env;
  std::error_code ec;
  std::vector<fs::path> candidates;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back(self.parent_path() / "relact-worker");
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&findWorkerExecutable), &info) && info.dli_fname) {
    fs::path lib = fs::absolute(info.dli_fname, ec).parent_path();
    candidates.push_back(lib / "relact-worker");
    candidates.push_back(lib.parent_path() / "bin" / "relact-worker");
    candidates.push_back(lib.parent_path().parent_path() / "bin" / "relact-worker");
  }
  for (const fs::path& p : candidates)
    if (access(p.c_str(), X_OK) == 0) return p.string();
  return {};
}

}  // namespace relact::internal
