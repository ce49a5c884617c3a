// Activities that exercise the kernel: they throw from a chosen method, count their steps,
// report user states and keep a worker busy until asked to stop.
#include <chrono>
#include <thread>

#include <relact/sdk.h>

using namespace relact;

/// Throws from the method named by its parameter throw_in (configure, step, interrupt,
/// destructor); `kind` picks the exception: file, move, std, int (not an std::exception).
struct Thrower : ActivityS {
  std::string where;
  void configure() override {
    where = params.stringOr("throw_in", "");
    maybeThrow("configure");
  }
  void activitySpinnerStep(double) override { maybeThrow("step"); }
  void interruptHandler(int signum) override {
    maybeThrow("interrupt");
    ActivityS::interruptHandler(signum);
  }
  ~Thrower() noexcept(false) override {
    if (where == "destructor") throw std::runtime_error("thrown from the destructor");
  }
  void maybeThrow(const std::string& here) {
    if (where != here) return;
    std::string kind = params.stringOr("kind", "");
    std::string msg = "thrown from " + here;
    if (kind == "file") throw FileException(msg);
    if (kind == "move") throw MoveException(msg);
    if (kind == "std") throw std::runtime_error(msg);
    if (kind == "int") throw 42;
    throw ActivityException(msg);
  }
};
RELACT_REGISTER_ACTIVITY(Thrower, "Thrower")

struct ThrowInConstructor : ActivityS {
  ThrowInConstructor() { throw std::runtime_error("thrown from the constructor"); }
};
RELACT_REGISTER_ACTIVITY(ThrowInConstructor, "ThrowInConstructor")

/// Counts its steps into the fact (steps Counter){ n=N }.
struct Counter : ActivityS {
  int n = 0;
  void activitySpinnerStep(double) override {
    ++n;
    setFact("(steps " + fact.substr(1, fact.size() - 2) + "){ n=" + std::to_string(n) + " }");
  }
};
RELACT_REGISTER_ACTIVITY(Counter, "Counter")

/// Puts itself in the user state given by its parameter `state` (default 243).
struct UserState : ActivityS {
  void configure() override { changeState(static_cast<int>(params.numberOr("state", 243))); }
};
RELACT_REGISTER_ACTIVITY(UserState, "UserState")

/// A worker that runs until it is asked to stop (or `ignore_stop=true`: a worker that hangs
/// for `hang` seconds regardless).
struct Forever : ThreadedActivity {
  void open() override {
    double hang = params.numberOr("hang", 0.0);
    auto start = std::chrono::steady_clock::now();
    while (true) {
      double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (hang > 0 ? elapsed > hang : stopRequested()) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }
};
RELACT_REGISTER_ACTIVITY(Forever, "Forever")

/// A worker that computes for `work` wall seconds and then converges or throws `kind`.
struct Worker : ThreadedActivity {
  void open() override {
    std::this_thread::sleep_for(std::chrono::duration<double>(params.numberOr("work", 0.01)));
    std::string kind = params.stringOr("kind", "");
    if (kind == "file") throw FileException("worker: specs missing");
    if (kind == "std") throw std::runtime_error("worker: std::runtime_error");
    setFact("(result Worker){ value=42 }");
    changeState(CONV);
  }
};
RELACT_REGISTER_ACTIVITY(Worker, "Worker")
