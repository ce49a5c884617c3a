// Ctrl+C as the kernel takes it: one request interrupts, a second within 2 s (or two at once)
// quits.
#include <doctest/doctest.h>

#include "core/InterruptRequests.h"

using relact::internal::InterruptRequests;
using Action = InterruptRequests::Action;

TEST_CASE("one interrupt, then another after 2 s, interrupt; a second within 2 s quits") {
  InterruptRequests interrupts;
  CHECK(interrupts.take(10.0) == Action::None);
  interrupts.request();
  CHECK(interrupts.pending() == 1);
  CHECK(interrupts.take(10.0) == Action::Interrupt);
  CHECK(interrupts.pending() == 0);
  interrupts.request();
  CHECK(interrupts.take(12.5) == Action::Interrupt);
  CHECK_FALSE(interrupts.quitRequested());
  interrupts.request();
  CHECK(interrupts.take(13.0) == Action::Quit);
  CHECK(interrupts.quitRequested());
  CHECK(interrupts.received() == 3);
  CHECK(interrupts.handled() == 3);
}

TEST_CASE("two requests taken at once quit") {
  InterruptRequests interrupts;
  interrupts.request();
  interrupts.request();
  CHECK(interrupts.take(100.0) == Action::Quit);
  CHECK(interrupts.handled() == 1);
  CHECK(interrupts.received() == 2);
}
