#include "isolation/FatalSignalGuard.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <stdexcept>

namespace relact::internal {

namespace {

FatalSignalGuard* g_guard = nullptr;
std::atomic<bool> g_handling{false};
// What the signal handler hands to the rescue thread.
sem_t g_wake;
std::atomic<int> g_signum{0};
std::atomic<bool> g_onKernelThread{false};
std::atomic<bool> g_retiring{false};
struct sigaction g_previous[NSIG];
constexpr std::size_t kAltStackSize = 256 * 1024;

void restoreDefaults() {
  for (int s : FatalSignalGuard::kSignals) signal(s, SIG_DFL);
}

}  // namespace

FatalSignalGuard::FatalSignalGuard(Handler handler)
    : handler_(std::move(handler)), thread_(pthread_self()) {
  if (g_guard) throw std::logic_error("FatalSignalGuard: one guard at a time");
  altStack_ = std::malloc(kAltStackSize);
  if (altStack_) {
    stack_t stack{};
    stack.ss_sp = altStack_;
    stack.ss_size = kAltStackSize;
    sigaltstack(&stack, nullptr);
  }
  sem_init(&g_wake, 0, 0);
  g_retiring = false;
  rescuer_ = std::thread([this] { rescue(); });
  g_guard = this;
  struct sigaction action {};
  action.sa_handler = &FatalSignalGuard::onSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_ONSTACK;
  for (int s : kSignals) sigaction(s, &action, &g_previous[s]);
}

FatalSignalGuard::~FatalSignalGuard() {
  for (int s : kSignals) sigaction(s, &g_previous[s], nullptr);
  g_guard = nullptr;
  g_retiring = true;
  sem_post(&g_wake);
  rescuer_.join();
  sem_destroy(&g_wake);
  // The alternate stack belongs to the thread that made the guard; from another one it is
  // left (and leaked) rather than freed under that thread.
  if (altStack_ && pthread_equal(pthread_self(), thread_)) {
    stack_t off{};
    off.ss_flags = SS_DISABLE;
    sigaltstack(&off, nullptr);
    std::free(altStack_);
  }
}

void FatalSignalGuard::onSignal(int signum) {
  // A fault while handling one (or on another thread meanwhile) ends the process by it.
  if (g_handling.exchange(true) || !g_guard) {
    restoreDefaults();
    raise(signum);
    return;
  }
  restoreDefaults();
  alarm(5);  // a handler stuck on a lock the crash left held must not keep the process alive
  g_signum = signum;
  g_onKernelThread = pthread_equal(pthread_self(), g_guard->thread_) != 0;
  sem_post(&g_wake);
  for (;;) pause();  // the rescue thread ends the process
}

void FatalSignalGuard::rescue() {
  while (sem_wait(&g_wake) != 0) {
  }
  if (g_retiring) return;
  int signum = g_signum;
  handler_(signum, g_onKernelThread);
  raise(signum);  // a handler that returns: the default action, as without a guard
}

EmergencyExitReason& emergencyExitReason() {
  static EmergencyExitReason reason;
  return reason;
}

}  // namespace relact::internal
