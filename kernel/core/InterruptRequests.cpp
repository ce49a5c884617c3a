#include "core/InterruptRequests.h"

namespace relact::internal {

InterruptRequests::Action InterruptRequests::take(double now) {
  int pending = pending_.exchange(0);
  if (pending == 0) return Action::None;
  handled_.fetch_add(1);
  if (pending > 1 || now - lastInterruptWall_ < 2.0) {
    quit_ = true;
    return Action::Quit;
  }
  lastInterruptWall_ = now;
  return Action::Interrupt;
}

}  // namespace relact::internal
