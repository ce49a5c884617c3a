// Isolation and the watchdog (docs/isolation.md): the kernel's half. Which activity types run in
// relact-worker processes, and what happens when Ctrl+C finds the kernel thread stuck inside a
// plugin's code.
#include <algorithm>
#include <cstdio>
#include <cstring>

#include "core/Kernel.h"

namespace relact::internal {

bool Kernel::isolated(const std::string& type) const {
  auto named = [&](const std::vector<std::string>& list) {
    return std::find(list.begin(), list.end(), type) != list.end();
  };
  return options_.isolateAll || named(options_.isolate) || named(scenario_.isolate);
}

ActivityPlacement* Kernel::placementFor(const std::string& type) {
  if (!isolated(type)) return nullptr;
  if (!workers_) {
    WorkerLimits limits;
    limits.stepTimeout = scenario_.kernel.stepTimeout;
    limits.memoryMb = scenario_.kernel.workerMemoryMb;
    limits.spinMicros = scenario_.kernel.workerSpinUs;
    limits.executable = findWorkerExecutable();
    limits.cacheDir = loader_.cacheDir();
    workers_ = std::make_unique<WorkerPlacement>(world_.get(), limits);
  }
  return workers_.get();
}

void Kernel::startWatchdog() {
  if (!options_.emergencyExit) return;
  watchdog_.guardInterrupts([this] { return interrupts_.received(); },
                            [this] { return interrupts_.pending(); },
                            [this](const std::string& stuckIn, double seconds) {
                              takeOverStuckRun(stuckIn, seconds);
                            });
  watchdog_.guardFatalSignals([this](int signum, bool onKernelThread) {
    // On the guard's rescue thread while the faulting thread is parked, best effort
    // (FatalSignalGuard): the activity that was being called gets its error fact, the events
    // and the final state are written, and the user learns which type to isolate.
    std::string who, what;
    bool inPlugin = onKernelThread && watchdog_.inPlugin(&who, &what);
    std::string signal = signalName(signum) + " (" + strsignal(signum) + ")";
    if (inPlugin)
      endRunFromPlugin(who, signal + " in " + what + " of " + who, signal + " in " + what,
                       128 + signum);
    else
      endRunFromPlugin("",
                       signal + (onKernelThread ? " in the kernel's own code"
                                                : " on an activity's thread") +
                           ": the run ended; --isolate-all runs every activity in its own process",
                       "", 128 + signum);
  });
}

void Kernel::guardExit() {
  if (!options_.emergencyExit || exitGuard_) return;
  exitGuard_ = std::make_unique<ExitGuard>([this](int status) { endRunOnPluginExit(status); });
}

void Kernel::endRunOnPluginExit(int status) {
  // From exit()'s handlers: the kernel's own exit (no plugin call in progress), or one on
  // another thread than the call's (an activity's worker thread), goes on; a plugin's call's
  // ends the run as a crash does, with its status.
  std::string who, what;
  if (!watchdog_.inPluginOnThisThread(&who, &what)) return;
  std::string call = "exit(" + std::to_string(status) + ") in " + what;
  endRunFromPlugin(who, call + " of " + who, call, status);
}

void Kernel::endRunFromPlugin(const std::string& who, const std::string& line,
                              const std::string& errorMessage, int exitCode) {
  std::string message = line;
  if (!who.empty()) {
    std::string type = who.substr(1, who.find_first_of(" )") - 1);
    message += ": the run ended; to survive this, run the type in its own process: --isolate " +
               type;
    if (ActivityHost* host = activities_.find(who))
      host->markError(errorMessage + " ended the kernel's process (isolate " + type +
                      " to survive it)");
  }
  for (const StateChange& change : state_.takeChanges()) {
    FactEvent event{time(), change.op, change.fact.text()};
    for (const FactListener& listener : listeners_) listener(event);
  }
  emergencyExitReason() = {message, exitCode};
  options_.emergencyExit();
  std::_Exit(exitCode);
}

void Kernel::takeOverStuckRun(const std::string& stuckIn, double seconds) {
  // The kernel thread is inside plugin code and is parked should it ever return, so this thread
  // alone touches the kernel now. The state is consistent (its lock is not held by plugin code);
  // changes made since the last tick boundary go to the event log before the end.
  char took[32];
  std::snprintf(took, sizeof took, "%.1f", seconds);
  logger_.error("kernel", "second interrupt within 2 s while " + stuckIn +
                              " has not returned for " + took +
                              " s: writing the final state and exiting without it");
  for (const StateChange& change : state_.takeChanges()) {
    FactEvent event{time(), change.op, change.fact.text()};
    for (const FactListener& listener : listeners_) listener(event);
  }
  options_.emergencyExit();
  std::_Exit(130);
}

}  // namespace relact::internal
