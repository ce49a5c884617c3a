#include "core/StepWatchdog.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <vector>

#include "core/WallClock.h"

namespace relact::internal {

namespace {

std::string milliseconds(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f ms", seconds * 1e3);
  return text;
}

}  // namespace

StepWatchdog::~StepWatchdog() {
  stopping_.store(true);
  if (thread_.joinable()) thread_.join();
}

void StepWatchdog::enter(const std::string& who, const char* what) {
  who_ = &who;
  what_ = what;
  callThread_ = pthread_self();
  if (thread_.joinable()) {  // only the watchdog thread reads it
    std::lock_guard<std::mutex> lock(callMutex_);
    callName_.assign(what).append(" of ").append(who);
  }
  enteredAt_.store(wallSeconds(), std::memory_order_relaxed);
  callNumber_.fetch_add(1, std::memory_order_relaxed);
  phase_.store(InPlugin, std::memory_order_release);
}

void StepWatchdog::leave() {
  int expected = InPlugin;
  if (!phase_.compare_exchange_strong(expected, InKernel, std::memory_order_acq_rel)) {
    // The watchdog owns the kernel now and is ending the process: this thread must not touch
    // anything again.
    for (;;) pause();
  }
  double took = wallSeconds() - enteredAt_.load(std::memory_order_relaxed);
  if (budget_ > 0 && took > budget_ && std::string(what_) == "activitySpinnerStep") report(*who_, what_, took);
}

void StepWatchdog::report(const std::string& who, const char* what, double seconds) {
  // Once a second per activity at most: a slow step every tick would flood the log.
  Overruns& o = overruns_[who];
  double now = wallSeconds();
  if (now - o.lastReport < 1.0) {
    ++o.suppressed;
    return;
  }
  std::string line = std::string(what) + " took " + milliseconds(seconds) +
                     ", over kernel.step_budget (" + milliseconds(budget_) + ")";
  if (o.suppressed > 0)
    line += "; " + std::to_string(o.suppressed) + " more slow steps in the last second";
  logger_.warning(who, line);
  o.lastReport = now;
  o.suppressed = 0;
}

void StepWatchdog::guardFatalSignals(FatalSignalGuard::Handler onFatal) {
  if (!fatalSignals_) fatalSignals_ = std::make_unique<FatalSignalGuard>(std::move(onFatal));
}

bool StepWatchdog::inPluginOnThisThread(std::string* who, std::string* what) const {
  return inPlugin(who, what) && pthread_equal(callThread_, pthread_self());
}

bool StepWatchdog::inPlugin(std::string* who, std::string* what) const {
  if (phase_.load(std::memory_order_acquire) != InPlugin || !who_) return false;
  *who = *who_;
  *what = what_;
  return true;
}

void StepWatchdog::guardInterrupts(std::function<std::uint64_t()> received,
                                   std::function<int()> pending,
                                   std::function<void(const std::string&, double)> takeOver) {
  if (thread_.joinable()) return;
  received_ = std::move(received);
  pending_ = std::move(pending);
  takeOver_ = std::move(takeOver);
  thread_ = std::thread([this] { watch(); });
}

void StepWatchdog::watch() {
  std::uint64_t seen = received_();
  std::vector<double> arrivals;  // wall times of the interrupts seen, the last two kept
  std::uint64_t warnedCall = 0;
  while (!stopping_.load()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    double now = wallSeconds();
    std::uint64_t got = received_();
    for (; seen < got; ++seen) arrivals.push_back(now);
    if (arrivals.size() > 2) arrivals.erase(arrivals.begin(), arrivals.end() - 2);
    if (phase_.load(std::memory_order_acquire) != InPlugin || pending_() == 0) continue;
    double stuck = now - enteredAt_.load(std::memory_order_relaxed);
    if (stuck < 0.1) continue;  // the kernel thread will see the interrupt itself
    std::string where;
    {
      std::lock_guard<std::mutex> lock(callMutex_);
      where = callName_;
    }
    bool second = arrivals.size() == 2 && arrivals[1] - arrivals[0] < 2.0;
    if (!second) {
      std::uint64_t call = callNumber_.load(std::memory_order_relaxed);
      if (warnedCall != call)
        logger_.warning("kernel", "interrupt: " + where + " has not returned for " +
                                      milliseconds(stuck) +
                                      "; a second Ctrl+C within 2 s ends the run without it");
      warnedCall = call;
      continue;
    }
    int expected = InPlugin;
    if (phase_.compare_exchange_strong(expected, TakenOver, std::memory_order_acq_rel))
      takeOver_(where, stuck);
  }
}

}  // namespace relact::internal
