// @NAME@: a relact activity whose work runs on a worker thread (relact::ThreadedActivity,
// docs/writing-an-activity.md), so the kernel's ticks never wait for it in real time. Made by
// `relact new-activity --threaded` as a working example; replace the example work with yours.
//   (@NAME@){ terms=1000000 }   sums 1/k² for k = 1..terms (it tends to π²/6) on the worker,
//                               then sets (result @NAME@){ value=... } and converges
// Ctrl+C or removing the fact stops the worker early: (abort @NAME@), no result.
// Errors: an unknown parameter, or terms that is not a whole number > 0, gives
// (error @NAME@){ msg="..." }.
#include <relact/sdk.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <string>

struct @NAME@ : relact::ThreadedActivity {
  double terms = 1e6;
  std::atomic<bool> completed{false};  ///< set by the worker, read by the destructor

  // On the kernel's thread, once, before the worker starts: read and check the parameters here
  // so that bad input is an error state at once.
  void configure() override {
    checkParams({{"terms", relact::ParamType::Number}});  // every parameter, with its type
    terms = positiveParam("terms", 1e6);
    if (terms != std::floor(terms))
      throw relact::ActivityException(name() + ": parameter terms must be a whole number, got " +
                                      formatNumber(terms));
  }

  // On the worker thread. Every ActivityS helper is safe here. Look at stopRequested() often:
  // it turns true on Ctrl+C and when the fact is removed, and the kernel waits only 2 s.
  void open() override {
    double sum = 0.0;
    for (double k = 1; k <= terms; ++k) {
      if (std::fmod(k, 4096.0) == 0.0 && stopRequested()) return;
      sum += 1.0 / (k * k);
    }
    if (stopRequested()) return;
    char value[64];
    std::snprintf(value, sizeof value, "%.17g", sum);
    setFact(about("result") + "{ value=" + value + " }");
    completed = true;
    finishWith(relact::CONV);  // an interrupt that arrived meanwhile keeps its ABORT
  }

  // On the kernel's thread, every tick, also while open() runs (in lockstep simulated time waits
  // for the worker). Progress reports or watchdogs go here; the example needs none.
  void activitySpinnerStep(double) override {}

  // Ctrl+C (signum 2), on the kernel's thread. The base class asks the worker to stop and sets
  // ABORT; a strategy (rules) can react to (abort @NAME@) while the kernel keeps running.
  void interruptHandler(int signum) override {
    log(name() + ": interrupted, stopping the worker");
    relact::ThreadedActivity::interruptHandler(signum);
  }

  // The fact was removed (or the kernel shuts down); the worker has ended by now. Facts can no
  // longer be changed from here, the log still works.
  ~@NAME@() override { log(name() + (completed ? ": done" : ": stopped before the end")); }

  // "(result @NAME@ a b)" for the fact "(@NAME@ a b)": a fact about this very activity.
  std::string about(const std::string& word) const { return "(" + word + " " + fact.substr(1); }
};

RELACT_REGISTER_ACTIVITY(@NAME@, "@NAME@")
