#include "core/ActivityHost.h"

#include <filesystem>

#include "relational/FactParser.h"

namespace relact::internal {
namespace fs = std::filesystem;

std::vector<std::string> stateTupleFor(int statenum, const std::vector<std::string>& activity) {
  std::vector<std::string> tuple;
  tuple.reserve(activity.size() + 1);
  tuple.push_back(relact::stateName(statenum));
  tuple.insert(tuple.end(), activity.begin(), activity.end());
  return tuple;
}

ActivityHost::ActivityHost(const KernelServices& services, Fact fact, ActivityType type)
    : services_(services), fact_(std::move(fact)), key_(fact_.tupleString()),
      type_(std::move(type)) {}

ActivityHost::~ActivityHost() {
  if (instance_) stop(2.0);
}

ActivityPlacement& ActivityHost::placement() {
  static InProcessPlacement inProcess;
  return services_.placement ? *services_.placement : inProcess;
}

void ActivityHost::start() {
  setState(CONFIGURE, "");
  Outcome outcome;
  {
    StepWatchdog::Call call(services_.watchdog, key_, "constructor");
    PlacedType placed{type_.name, type_.factory,
                      type_.library ? type_.library->loadedCopy() : type_.file};
    instance_ = placement().create(placed, &outcome);
  }
  if (!instance_) return fail(outcome, "constructor");
  {
    StepWatchdog::Call call(services_.watchdog, key_, "configure");
    outcome = instance_->configure(this, key_, fact_.symbols, fact_.params);
  }
  if (!outcome.ok) return fail(outcome, "configure");
  if (stateNumber() == CONFIGURE) setKernelState(RUNNING, "");
  if (stateNumber() != RUNNING) return;
  outcome = instance_->start();
  if (!outcome.ok) fail(outcome, "start");
}

void ActivityHost::configureOnly() {
  setState(CONFIGURE, "");
  Outcome outcome;
  instance_ = type_.factory->create(&outcome);
  if (!instance_) return fail(outcome, "constructor");
  outcome = instance_->configure(this, key_, fact_.symbols, fact_.params);
  if (!outcome.ok) return fail(outcome, "configure");
  if (stateNumber() == CONFIGURE) setKernelState(RUNNING, "");
}

void ActivityHost::step(double dt) {
  if (!instance_ || failed_ || suspended_) return;
  if (instance_->workerFailed()) {
    // The worker's exception has set the state already; like any other failure, it ends the
    // steps.
    failed_ = true;
    services_.logger->error(key_, "worker thread failed (see the state fact); no more steps");
    return;
  }
  Outcome outcome;
  {
    StepWatchdog::Call call(services_.watchdog, key_, "activitySpinnerStep");
    outcome = instance_->step(dt);
  }
  if (!outcome.ok) fail(outcome, "activitySpinnerStep");
}

void ActivityHost::interrupt(int signum) {
  if (!instance_) return;
  Outcome outcome;
  {
    StepWatchdog::Call call(services_.watchdog, key_, "interruptHandler");
    outcome = instance_->interrupt(signum);
  }
  if (!outcome.ok) fail(outcome, "interruptHandler");
}

bool ActivityHost::workerRunning() const { return instance_ && instance_->workerRunning(); }

bool ActivityHost::suspendForReload() {
  suspended_ = true;
  return !instance_ || instance_->stopWorker(0.0);
}

void ActivityHost::markError(const std::string& message) {
  failed_ = true;
  services_.logger->error(key_, message);
  setKernelState(ERROR, message);
}

bool ActivityHost::stop(double timeoutSeconds) {
  detached_ = true;
  // When the activity's fact is gone (not a restart for new parameters or a hot reload), its
  // destructor may still remove the facts it asserted, e.g. a sensor's readings.
  destructorMayApplyFacts_ = !services_.state->matches(fact_.symbols);
  bool done = tryDestroy(timeoutSeconds);
  removeStateFact();
  return done;
}

bool ActivityHost::tryDestroy(double timeoutSeconds) {
  if (!instance_) return true;
  bool stopped;
  {
    StepWatchdog::Call call(services_.watchdog, key_, "stopping the worker of");
    stopped = instance_->stopWorker(timeoutSeconds);
  }
  if (!stopped) return false;
  inDestructor_ = true;
  Outcome outcome;
  {
    StepWatchdog::Call call(services_.watchdog, key_, "destructor");
    outcome = instance_->destroy();
  }
  inDestructor_ = false;
  instance_ = nullptr;
  if (!outcome.ok)
    services_.logger->error(key_, "destructor threw: " + outcome.message);
  return true;
}

void ActivityHost::fail(const Outcome& outcome, const char* where) {
  failed_ = true;
  services_.logger->error(key_, std::string(where) + ": " + outcome.message);
  // A crash or a kill of the worker process the activity ran in names the signal.
  std::string signal = instance_ ? placement().processFault(*instance_) : std::string();
  setKernelState(outcome.state, outcome.message, signal);
}

void ActivityHost::setKernelState(int statenum, const std::string& message,
                                  const std::string& signal) {
  // The activity's own statenum follows, as if it had called changeState itself.
  if (instance_) instance_->activity().statenum = statenum;
  writeState(statenum, message, signal);
}

int ActivityHost::stateNumber() const {
  std::lock_guard<std::mutex> lock(stateMutex_);
  return state_;
}

void ActivityHost::setState(int statenum, const std::string& message) {
  writeState(statenum, message, "");
}

void ActivityHost::writeState(int statenum, const std::string& message,
                              const std::string& signal) {
  if (detached_) return;
  std::lock_guard<std::mutex> lock(stateMutex_);
  Fact stateFact;
  stateFact.symbols = stateTupleFor(statenum, fact_.symbols);
  if (!message.empty()) stateFact.params.set("msg", message);
  if (!signal.empty()) stateFact.params.set("signal", signal);
  services_.state->withExclusive([&](RelationalState& state) {
    if (!stateTuple_.empty() && stateTuple_ != stateFact.symbols) state.remove(stateTuple_);
    state.add(stateFact);
    return 0;
  });
  state_ = statenum;
  stateTuple_ = stateFact.symbols;
}

void ActivityHost::removeStateFact() {
  std::lock_guard<std::mutex> lock(stateMutex_);
  if (stateTuple_.empty()) return;
  services_.state->withExclusive([&](RelationalState& state) { return state.remove(stateTuple_); });
  stateTuple_.clear();
}

std::string ActivityHost::applyFact(const std::string& text) {
  if (detached_ && !(inDestructor_ && destructorMayApplyFacts_)) return {};
  try {
    services_.state->apply(parseFact(text, key_));
    return {};
  } catch (const std::exception& e) {
    return std::string("setFact: ") + e.what();
  }
}

int ActivityHost::truth(const std::string& text, std::string* error) {
  try {
    return services_.state->matches(FactPattern(parseFact(withParentheses(text), key_))) ? 1 : 0;
  } catch (const std::exception& e) {
    if (error) *error = std::string("isTrue: ") + e.what();
    return -1;
  }
}

std::vector<std::string> ActivityHost::query(const std::string& pattern, std::string* error) {
  try {
    return services_.state->query(FactPattern(parseFact(pattern, key_)));
  } catch (const std::exception& e) {
    if (error) *error = std::string("query: ") + e.what();
    return {};
  }
}

void ActivityHost::log(LogLevel level, const std::string& message) {
  services_.logger->log(level, key_, message);
}

std::string ActivityHost::resolvePath(const std::string& path, bool output) const {
  fs::path p(path);
  if (p.is_absolute()) return p.string();
  const std::string& base = output ? services_.outputDir : services_.inputDir;
  return (fs::path(base) / p).lexically_normal().string();
}

}  // namespace relact::internal
