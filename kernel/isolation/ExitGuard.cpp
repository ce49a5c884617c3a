#include "isolation/ExitGuard.h"

#include <atomic>
#include <cstdlib>

namespace relact::internal {

namespace {

std::atomic<ExitGuard*> g_exitGuard{nullptr};
std::atomic<bool> g_exiting{false};

}  // namespace

ExitGuard::ExitGuard(Handler handler) : handler_(std::move(handler)) {
  // One guard at a time: a second one (a second kernel in the process) stays inert.
  ExitGuard* none = nullptr;
  g_exitGuard.compare_exchange_strong(none, this);
  // Exit handlers cannot be removed: one for the process, which finds the guard of the day.
  static const bool registered = on_exit(&ExitGuard::onExit, nullptr) == 0;
  (void)registered;
}

ExitGuard::~ExitGuard() {
  ExitGuard* self = this;
  g_exitGuard.compare_exchange_strong(self, nullptr);
}

void ExitGuard::onExit(int status, void*) {
  ExitGuard* guard = g_exitGuard.load();
  if (!guard || g_exiting.exchange(true)) return;
  guard->handler_(status);
  g_exiting.store(false);
}

}  // namespace relact::internal
