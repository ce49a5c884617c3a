// A plugin that fails in every way a buggy plugin does, for the isolation and watchdog suites.
//   (Faulty NAME){ fault="segv" in="step" after=3 }
//   (FaultyWorker NAME){ fault="throw_std" }      the fault happens in open(), on the worker thread
// fault: throw_std, throw_other (not a std::exception), segv, abort, exit, fpe, trap (SIGILL),
//        bus (SIGBUS), slow (30 ms, no failure), loop (never returns), alloc (allocates without
//        bound); FaultyWorker also
//        never_stops (ignores stop requests) and finish_late (finishes after the interrupt).
// in (Faulty only): configure, step (default), interrupt, destructor. after: ticks of good
// steps before a fault in step.
#include <relact/sdk.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <thread>
#include <vector>

namespace {

using namespace relact;

volatile int g_zero = 0;
volatile int g_one = 1;

// The faults are meant to reach the hardware: under UBSan the null store and the division by
// zero would end the worker with UBSan's report and exit code instead of SIGSEGV and SIGFPE.
__attribute__((no_sanitize("null", "integer-divide-by-zero")))
void injectFault(const std::string& fault, const std::string& where) {
  if (fault == "throw_std") throw std::runtime_error("Faulty: std::runtime_error in " + where);
  if (fault == "throw_other") throw 42;
  if (fault == "segv") {
    volatile int* p = nullptr;
    *p = 1;
  }
  if (fault == "abort") std::abort();
  if (fault == "exit") std::exit(3);
  if (fault == "fpe") {
    volatile int x = g_one / g_zero;  // both volatile: a real division, not a comparison
    (void)x;
  }
  if (fault == "trap") __builtin_trap();
  if (fault == "bus") std::raise(SIGBUS);
  if (fault == "slow") std::this_thread::sleep_for(std::chrono::milliseconds(30));
  if (fault == "loop")
    for (volatile bool forever = true; forever;) {
    }
  if (fault == "alloc") {
    std::vector<char*> hoard;
    for (;;) {
      char* block = new char[16 << 20];
      std::memset(block, 1, 16 << 20);  // resident, not just reserved
      hoard.push_back(block);
    }
  }
}

struct Faulty : ActivityS {
  std::string fault;
  std::string where;
  double after = 0;
  int steps = 0;

  void configure() override {
    fault = params.stringOr("fault", "");
    where = params.stringOr("in", "step");
    after = params.numberOr("after", 0);
    if (where == "configure") injectFault(fault, where);
  }
  void activitySpinnerStep(double) override {
    if (statenum == ERROR) setFact("(stepped_after_failure " + symbols.back() + ")");
    if (where == "step" && steps++ >= after) injectFault(fault, where);
  }
  void interruptHandler(int signum) override {
    if (where == "interrupt") injectFault(fault, where);
    ActivityS::interruptHandler(signum);
  }
  ~Faulty() noexcept(false) override {
    if (where == "destructor") injectFault(fault, where);
  }
};

struct FaultyWorker : ThreadedActivity {
  std::string fault;

  void configure() override { fault = params.stringOr("fault", ""); }
  void open() override {
    if (fault == "never_stops") {
      for (volatile bool forever = true; forever;) std::this_thread::yield();
    }
    if (fault == "finish_late") {
      // Work that completes only after the interrupt arrived, as a solver writing its result.
      while (!stopRequested()) std::this_thread::yield();
      if (!finishWith(CONV)) setFact("(finish_refused " + symbols.back() + ")");
      return;
    }
    injectFault(fault, "open");
    finishWith(CONV);
  }
  void activitySpinnerStep(double) override {
    // In process a failed worker's activity used to be stepped on; the kernel must stop.
    if (statenum == ERROR) setFact("(stepped_after_failure " + symbols.back() + ")");
  }
};

}  // namespace

RELACT_REGISTER_ACTIVITY(Faulty, "Faulty")
RELACT_REGISTER_ACTIVITY(FaultyWorker, "FaultyWorker")
