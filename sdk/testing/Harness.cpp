#include "relact/testing/Harness.h"

#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "BundledPlugins.h"
#include "core/Kernel.h"
#include "relational/FactParser.h"

namespace relact::testing {
namespace fs = std::filesystem;
using namespace relact::internal;

namespace {
std::string freshTempDir(const char* what) {
  static std::atomic<int> counter{0};
  fs::path dir =
      fs::temp_directory_path() / ("relact-" + std::string(what) + "-" + std::to_string(getpid()) +
                                   "-" + std::to_string(counter++));
  fs::create_directories(dir);
  return dir.string();
}

// RELACT_ISOLATE=all (or TYPE,TYPE): the suite's activities run in worker processes, so that
// every plugin suite can be run a second time isolated (docs/isolation.md).
void applyIsolationFromEnvironment(KernelOptions& options) {
  const char* env = std::getenv("RELACT_ISOLATE");
  if (!env || !*env) return;
  std::string list = env;
  if (list == "all") {
    options.isolateAll = true;
    return;
  }
  std::string type;
  for (char c : list + ",") {
    if (c != ',') {
      type += c;
    } else if (!type.empty()) {
      options.isolate.push_back(type);
      type.clear();
    }
  }
}

std::string bundledFolderOrThrow() {
  std::string folder = harnessBundledPluginFolder();
  if (folder.empty())
    throw std::runtime_error(
        "Harness: loadBundledPlugins is set, but there is no lib/relact/plugins folder next to "
        "librelact_testing (set RELACT_PLUGIN_PATH)");
  return folder;
}
}  // namespace

struct Harness::Impl {
  std::string tempDir;
  std::string outputDir;
  std::unique_ptr<Kernel> kernel;
  std::vector<std::string> timeline;
  mutable std::mutex logMutex;
  std::vector<std::string> log;
};

Harness::Harness(const std::string& scenarioYaml, std::vector<std::string> pluginFiles,
                 HarnessOptions options)
    : impl_(std::make_unique<Impl>()) {
  impl_->tempDir = freshTempDir("harness");
  impl_->outputDir = options.outputDir.empty() ? impl_->tempDir : options.outputDir;
  std::string base = options.baseDir.empty() ? impl_->tempDir : options.baseDir;
  fs::path file = fs::path(base) / (".relact-harness-" + std::to_string(getpid()) + "-" +
                                    fs::path(impl_->tempDir).filename().string() + ".yaml");
  {
    std::ofstream out(file);
    out << scenarioYaml;
  }
  KernelOptions ko;
  ko.pluginFiles = std::move(pluginFiles);
  ko.loadBundledPlugins = false;  // the kernel would look next to the test executable
  if (options.loadBundledPlugins) ko.pluginFolders.push_back(bundledFolderOrThrow());
  ko.outputDir = impl_->outputDir;
  ko.logStream = options.verbose ? stderr : nullptr;
  applyIsolationFromEnvironment(ko);
  impl_->kernel = std::make_unique<Kernel>(ko);
  impl_->kernel->logger().setSink([this](const std::string& line) {
    std::lock_guard<std::mutex> lock(impl_->logMutex);
    impl_->log.push_back(line);
  });
  impl_->kernel->addListener([this](const FactEvent& e) {
    impl_->timeline.push_back((e.op == ChangeOp::Add ? "+ " : "- ") + e.fact);
  });
  try {
    Scenario scenario = loadScenario(file.string());
    fs::remove(file);
    impl_->kernel->load(scenario);
  } catch (...) {
    std::error_code ignored;
    fs::remove(file, ignored);
    throw;
  }
  if (!impl_->kernel->pluginRefusals().empty())
    throw std::runtime_error(impl_->kernel->pluginRefusals().front().what());
}

Harness::~Harness() {
  impl_->kernel.reset();
  std::error_code ignored;
  fs::remove_all(impl_->tempDir, ignored);
}

void Harness::fact(const std::string& text) {
  impl_->kernel->addFact(text);
}
bool Harness::isTrue(const std::string& text) const {
  return impl_->kernel->isTrue(text);
}
std::vector<std::string> Harness::query(const std::string& p) const {
  return impl_->kernel->query(p);
}
std::vector<std::string> Harness::facts() const {
  return impl_->kernel->facts();
}

void Harness::tick(int count) {
  for (int i = 0; i < count; ++i) impl_->kernel->tick();
}

void Harness::runFor(double seconds) {
  double end = time() + seconds;
  while (time() < end - 1e-9) impl_->kernel->tick();
}

bool Harness::runUntil(const std::string& text, double timeoutSeconds) {
  double end = time() + timeoutSeconds;
  while (!isTrue(text)) {
    if (time() >= end - 1e-9) return false;
    impl_->kernel->tick();
  }
  return true;
}

std::string Harness::startError(const std::string& fact, double seconds) {
  const Fact parsed = parseFact(fact, "Harness::startError");
  std::string arguments;
  for (const std::string& s : parsed.symbols) arguments += " " + s;
  const double end = time() + seconds;
  impl_->kernel->addFact(fact);
  std::string message;
  bool failed = false;
  do {
    impl_->kernel->tick();
    for (int state : {relact::ERROR, relact::FILEERR, relact::MOVEERR}) {
      const auto found = impl_->kernel->query("(" + relact::stateName(state) + arguments + ")");
      if (found.empty()) continue;
      failed = true;
      message = parseFact(found.front(), "state fact").params.stringOr("msg", "");
    }
  } while (!failed && time() < end - 1e-9);
  impl_->kernel->addFact(parsed.tupleString() + "!");
  impl_->kernel->tick();
  return message;
}

void Harness::interrupt() {
  impl_->kernel->requestInterrupt();
}

bool Harness::reload(const std::string& name, double wallSeconds) {
  // Simulated time passes only where a running kernel would tick anyway: one tick hands the
  // request over, the build loads in wall time, one tick swaps it in, and only a worker that
  // has to stop first takes more ticks. So a suite's timings do not depend on the machine.
  Kernel& kernel = *impl_->kernel;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(wallSeconds);
  auto waitWhile = [&](auto busy, bool ticking) {
    while (busy() && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      if (ticking) tick();
    }
  };
  const std::uint64_t before = kernel.reloads();
  kernel.requestReload(name);
  tick();
  waitWhile([&] { return kernel.reloadLoading(); }, false);
  tick();
  waitWhile([&] { return kernel.restartsPending(); }, true);
  waitWhile([&] { return kernel.reloadPending(); }, false);  // the old build is unloaded
  return kernel.reloads() > before && !kernel.reloadPending();
}
double Harness::time() const {
  return impl_->kernel->time();
}
const std::vector<std::string>& Harness::timeline() const {
  return impl_->timeline;
}
std::vector<std::string> Harness::log() const {
  std::lock_guard<std::mutex> lock(impl_->logMutex);
  return impl_->log;
}
World* Harness::world() {
  return impl_->kernel->world();
}
const std::string& Harness::outputDir() const {
  return impl_->outputDir;
}

}  // namespace relact::testing
