#pragma once
// Base for heavy activities (KOMO, §4.5): open() runs on a worker thread, so the spinner never
// blocks. The worker sees stopRequested() on interrupt and when the activity's fact is removed.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "relact/ActivityS.h"

namespace relact {

struct ThreadedActivity : ActivityS {
  /// The work. Runs once on a worker thread after configure(); throw to fail (the exception's
  /// state and message become the state fact), call changeState(CONV) when done.
  virtual void open() = 0;

  bool stopRequested() const { return stop_.load(std::memory_order_acquire); }
  void requestStop() { stop_.store(true, std::memory_order_release); }
  bool workerFinished() const { return finished_.load(std::memory_order_acquire); }
  bool workerStarted() const { return started_.load(std::memory_order_acquire); }

  /// From open(): sets the final state (CONV, typically) unless a stop was requested meanwhile
  /// (an interrupt or the fact's removal), atomically with the interrupt handler's ABORT: an
  /// interrupt that arrives while the work finishes leaves `abort`, never `conv`. Returns
  /// whether the state was set.
  bool finishWith(int finalState) {
    return changeStateUnless(finalState, [this] { return stopRequested(); });
  }
  /// True when open() ended with an exception (its state and message are already set).
  bool workerFailed() const { return failed_.load(std::memory_order_acquire); }

  /// Interrupt: ask the worker to stop and report ABORT.
  void interruptHandler(int signum) override {
    // Under the state lock, so that a finishWith racing with it sees the stop request.
    changeStateUnless(ABORT, [this] {
      requestStop();
      return false;
    });
    (void)signum;
  }

  ~ThreadedActivity() noexcept(false) override {
    // Normally joined by the kernel before destruction; never leave a joinable thread behind.
    requestStop();
    if (worker_.joinable()) worker_.join();
  }

 private:
  template <class T>
  friend class internal::ActivityInstanceImpl;

  template <class Barrier>
  void startWorker(Barrier barrier) {
    started_.store(true, std::memory_order_release);
    worker_ = std::thread([this, barrier] {
      barrier([this] { open(); });
      {
        std::lock_guard<std::mutex> lock(doneMutex_);
        finished_.store(true, std::memory_order_release);
      }
      doneCv_.notify_all();
    });
  }
  /// Requests a stop and waits up to timeout seconds; true when the worker has ended.
  bool stopAndJoin(double timeoutSeconds) {
    requestStop();
    if (!worker_.joinable()) return true;
    std::unique_lock<std::mutex> lock(doneMutex_);
    bool done = doneCv_.wait_for(lock, std::chrono::duration<double>(timeoutSeconds),
                                 [this] { return finished_.load(); });
    lock.unlock();
    if (done) worker_.join();
    return done;
  }

  std::atomic<bool> stop_{false};
  std::atomic<bool> started_{false};
  std::atomic<bool> finished_{false};
  std::atomic<bool> failed_{false};
  std::thread worker_;
  std::mutex doneMutex_;
  std::condition_variable doneCv_;
};

}  // namespace relact
