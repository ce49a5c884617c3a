// relact-worker: hosts the instances of one activity type for a kernel that isolates it
// (docs/isolation.md). Started by the kernel only:
//   relact-worker --channel FD --plugin FILE --type NAME --cache DIR --parent PID
#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <map>
#include <string>

#include "core/PluginLoader.h"
#include "isolation/WorkerRuntime.h"

namespace {

std::map<std::string, std::string> parseArguments(int argc, char** argv) {
  std::map<std::string, std::string> args;
  for (int i = 1; i + 1 < argc; i += 2)
    if (std::strncmp(argv[i], "--", 2) == 0) args[argv[i] + 2] = argv[i + 1];
  return args;
}

}  // namespace

// In a sanitizer build a fatal signal must still end the worker by that very signal (the kernel
// reports which one), not by the sanitizer's report and exit code.
#define RELACT_WORKER_SANITIZER_OPTIONS \
  "handle_segv=0:handle_sigbus=0:handle_sigfpe=0:handle_sigill=0:handle_abort=0"
extern "C" const char* __tsan_default_options() { return RELACT_WORKER_SANITIZER_OPTIONS; }
extern "C" const char* __asan_default_options() { return RELACT_WORKER_SANITIZER_OPTIONS; }
extern "C" const char* __ubsan_default_options() { return RELACT_WORKER_SANITIZER_OPTIONS; }

int main(int argc, char** argv) {
  using namespace relact::internal;
  std::map<std::string, std::string> args = parseArguments(argc, argv);
  for (const char* key : {"channel", "plugin", "type", "cache", "parent"}) {
    if (args.count(key)) continue;
    std::fprintf(stderr, "relact-worker: started by the kernel only (missing --%s)\n", key);
    return 2;
  }
  int parent = std::stoi(args["parent"]);
  // Die with the kernel; and Ctrl+C reaches the process group, but interrupts are the kernel's
  // to hand out (as interruptHandler calls), so the terminal's signals are ignored here.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (getppid() != parent) return 3;
  signal(SIGINT, SIG_IGN);
  signal(SIGHUP, SIG_IGN);
  signal(SIGPIPE, SIG_IGN);
  try {
    SharedChannel channel = SharedChannel::attach(std::stoi(args["channel"]));
    PluginLoader loader(args["cache"]);
    const ActivityFactory* factory = nullptr;
    std::string error;
    try {
      loader.loadFile(args["plugin"]);
      if (const ActivityType* type = loader.find(args["type"]))
        factory = type->factory;
      else
        error = "relact-worker: " + args["plugin"] + " provides no activity type " + args["type"];
    } catch (const PluginError& e) {
      error = std::string("relact-worker: ") + e.what();
    }
    WorkerRuntime runtime(std::move(channel), parent, factory, error);
    return runtime.run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "relact-worker: %s\n", e.what());
    return 2;
  }
}
