#include "isolation/CommandWaiter.h"

#include <sched.h>
#include <sys/prctl.h>

#include <algorithm>
#include <cmath>

namespace relact::internal {

namespace {

constexpr double kSleepSlice = 0.05;
constexpr double kLongestPeriod = 1.0;  // slower ticks are not worth waking up early for

double average(double old, double sample) { return old > 0 ? 0.8 * old + 0.2 * sample : sample; }

}  // namespace

void CommandWaiter::setSpin(double spinMicros) {
  spin_ = spinMicros > 0 ? spinMicros * 1e-6 : 0.0;
  // Waking up for the tick must be on time: no timer slack (50 us by default) for this thread.
  if (spin_ > 0) prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
}

bool CommandWaiter::spinUntil(std::uint32_t done, double until, bool mindTheKernelsCpu) {
  if (!mindTheKernelsCpu) return spinUntilChange(layout_.command.posted, done, until);
  return spinUntilChange(layout_.command.posted, done, until, &layout_.workerCpu,
                         &layout_.kernelCpu);
}

bool CommandWaiter::takeAnnouncement() {
  std::uint32_t announced = layout_.tickAnnouncements.load(std::memory_order_seq_cst);
  if (announced == announcements_) return false;
  double startedAt = layout_.tickStartedAt.load(std::memory_order_relaxed);
  double gap = startedAt - tickAt_;
  // Several at once (this side was busy): the period is unknown until the next one.
  period_ = announced == announcements_ + 1 && tickAt_ > 0 && gap > 0 && gap < kLongestPeriod
                ? gap
                : 0.0;
  announcements_ = announced;
  tickAt_ = startedAt;
  awaitingFirst_ = true;
  return true;
}

double CommandWaiter::nextCommandDue(double now) const {
  // This tick's first command when it has not come yet, else the next tick's.
  if (awaitingFirst_) return tickAt_ + leadIn_;
  if (period_ <= 0) return 0.0;
  double due = tickAt_ + period_ + leadIn_;
  // A tick that did not come in time (a pause): the one after.
  if (due + spin_ < now) due += std::ceil((now - spin_ - due) / period_) * period_;
  return due;
}

bool CommandWaiter::awaitDue(std::uint32_t done, double due) {
  ChannelSlot& slot = layout_.command;
  const double wakeAt = due - spin_ - wakeLate_;
  double now = steadySeconds();
  if (wakeAt > now) {
    const double sleep = std::min(wakeAt - now, kSleepSlice);
    if (sleepOnChange(slot.posted, slot.postedSleepers, done, sleep, &layout_.tickAnnouncements,
                      announcements_))
      return true;
    now = steadySeconds();
    if (now < wakeAt) return false;  // an announcement or the slice's end: think again
    wakeLate_ = std::min(average(wakeLate_, now - wakeAt), 10 * spin_);
  }
  // The kernel is in its tick or about to be: its CPU is no reason not to wait here.
  return spinUntil(done, std::max(due, now) + spin_, false);
}

void CommandWaiter::wait(std::uint32_t done) {
  ChannelSlot& slot = layout_.command;
  if (spin_ <= 0) {
    awaitChange(slot.posted, slot.postedSleepers, done, 0.0, kSleepSlice);
    return;
  }
  // The next instance's step of this tick, or in lockstep the next tick, comes right away.
  if (steadySeconds() < answeredAt_ + spin_ && spinUntil(done, answeredAt_ + spin_, true)) return;
  takeAnnouncement();
  double now = steadySeconds();
  double due = nextCommandDue(now);
  if (due > 0 && due + spin_ > now) {
    if (awaitDue(done, due)) return;
    if (takeAnnouncement() || steadySeconds() < due) return;  // the caller looks again
  }
  // Until a command, an announcement (which wakes this side too) or the slice's end.
  sleepOnChange(slot.posted, slot.postedSleepers, done, kSleepSlice, &layout_.tickAnnouncements,
                announcements_);
}

void CommandWaiter::arrived() {
  layout_.workerCpu.store(sched_getcpu(), std::memory_order_relaxed);
  takeAnnouncement();
  if (!awaitingFirst_) return;
  awaitingFirst_ = false;
  double leadIn = steadySeconds() - tickAt_;
  if (leadIn >= 0 && leadIn < kLongestPeriod) leadIn_ = average(leadIn_, leadIn);
}

}  // namespace relact::internal
