#include "ScriptSession.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "relact/State.h"
#include "relational/FactParser.h"

namespace relact::internal {
namespace {

KernelOptions kernelOptions(const SessionOptions& options) {
  KernelOptions k;
  // The bundled folder is found from /proc/self/exe, which is python here: the module passes
  // the folder it knows instead.
  k.loadBundledPlugins = false;
  k.pluginFolders = options.pluginFolders;
  k.outputDir = options.outputDir;
  k.logStream = options.quiet ? nullptr : stderr;
  return k;
}

std::string tupleOf(std::vector<std::string> symbols) {
  Fact f;
  f.symbols = std::move(symbols);
  return f.tupleString();
}

}  // namespace

SessionError::SessionError(const std::string& message) : std::runtime_error(message) {}

ScriptSession::ScriptSession(SessionOptions options)
    : options_(std::move(options)), kernel_(kernelOptions(options_)) {
  scenario_ = loadScenario(options_.scenarioFile);
  if (options_.clock) scenario_.kernel.clock = *options_.clock;
  for (const Fact& f : scenario_.facts) scenarioFacts_.push_back(toString(f));
  if (!options_.rules) scenario_.rules = RuleSet{};
  if (!options_.facts) scenario_.facts.clear();
  lockstep_ = scenario_.kernel.clock == ClockMode::Lockstep;
  scenarioTimeout_ = scenario_.kernel.timeout;
  std::error_code ignored;
  std::filesystem::create_directories(options_.outputDir, ignored);
  kernel_.addListener([this](const FactEvent& event) { onFact(event); });
  kernel_.load(scenario_);
  thread_ = std::thread([this] { kernelLoop(); });
}

ScriptSession::~ScriptSession() { close(); }

void ScriptSession::kernelLoop() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    changed_.wait(lock, [this] { return closing_ || mustTick(); });
    if (closing_) return;
    lock.unlock();
    const std::uint64_t before = kernel_.ticks();
    std::string error;
    try {
      kernel_.tick();
    } catch (const std::exception& e) {
      error = e.what();
    }
    lock.lock();
    if (!error.empty()) {
      failure_ = "kernel: " + error;
      finishAll(WaitStatus::Failed);
    } else if (kernel_.ticks() == before) {
      // tick() does nothing once the kernel has seen a second interrupt within 2 s.
      failure_ = "the kernel shut down after a second interrupt within 2 s";
      finishAll(WaitStatus::Closed);
    } else {
      finishWaits();
    }
    changed_.notify_all();
  }
}

bool ScriptSession::mustTick() const {
  if (!failure_.empty()) return false;
  if (!lockstep_) return true;
  for (const auto& [id, wait] : waits_)
    if (wait.status == WaitStatus::Pending) return true;
  return false;
}

void ScriptSession::onFact(const FactEvent& event) {
  std::lock_guard<std::mutex> lock(mutex_);
  const bool added = event.op == ChangeOp::Add;
  events_.push_back({event.time, added, event.fact});
  Fact fact;
  try {
    fact = parseFact(event.fact, "kernel event");
  } catch (const std::exception&) {
    return;  // the kernel prints facts that parse back (docs/facts-and-rules.md); nothing to count
             // otherwise
  }
  if (fact.symbols.size() < 2 || !relact::isStateName(fact.symbols.front())) return;
  const std::string key = tupleOf({fact.symbols.begin() + 1, fact.symbols.end()});
  ++stateChanges_[key];
  const std::string tuple = fact.tupleString();
  auto current = stateFacts_.find(key);
  if (added) {
    stateFacts_[key] = {tuple, event.fact};
  } else if (current != stateFacts_.end() && current->second.first == tuple) {
    stateFacts_.erase(current);
  }
}

WaitStatus ScriptSession::evaluate(const Wait& wait) const {
  const WaitCondition& c = wait.condition;
  switch (c.kind) {
    case WaitCondition::Kind::ActivityChange:
      if (changesOf(c.activity) > wait.seenChanges) return WaitStatus::Done;
      break;
    case WaitCondition::Kind::FactHolds:
      for (const std::string& pattern : c.patterns)
        if (kernel_.isTrue(pattern)) return WaitStatus::Done;
      break;
    case WaitCondition::Kind::Time:
      break;
  }
  if (c.deadline >= 0 && kernel_.time() >= c.deadline - 1e-9)
    return c.kind == WaitCondition::Kind::Time ? WaitStatus::Done : WaitStatus::Timeout;
  return WaitStatus::Pending;
}

void ScriptSession::finishWaits() {
  for (auto& [id, wait] : waits_)
    if (wait.status == WaitStatus::Pending) wait.status = evaluate(wait);
}

void ScriptSession::finishAll(WaitStatus status) {
  for (auto& [id, wait] : waits_)
    if (wait.status == WaitStatus::Pending) wait.status = status;
}

std::uint64_t ScriptSession::changesOf(const std::string& key) const {
  auto it = stateChanges_.find(key);
  return it == stateChanges_.end() ? 0 : it->second;
}

void ScriptSession::requireOpen() const {
  if (closing_ || closed_) throw SessionError("relact: the session is closed");
}

void ScriptSession::fact(const std::string& text) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    requireOpen();
    if (!failure_.empty()) throw SessionError("relact: " + failure_);
  }
  const std::string key = parseFact(text, "fact").tupleString();  // InputError: no change
  {
    // A change of this activity's state from now on is news to the script (waitForActivity);
    // marked before the fact goes in, so that a realtime tick in between is not missed.
    std::lock_guard<std::mutex> lock(mutex_);
    seenChanges_[key] = changesOf(key);
  }
  kernel_.addFact(text);
}

bool ScriptSession::isTrue(const std::string& text) const {
  requireOpenLocked();
  return kernel_.isTrue(text);
}

std::vector<std::string> ScriptSession::query(const std::string& pattern) const {
  requireOpenLocked();
  return kernel_.query(pattern);
}

std::vector<std::string> ScriptSession::facts() const {
  requireOpenLocked();
  return kernel_.facts();
}

std::string ScriptSession::origin(const std::string& fact) const {
  requireOpenLocked();
  return kernel_.factOrigin(fact);
}

void ScriptSession::requireOpenLocked() const {
  std::lock_guard<std::mutex> lock(mutex_);
  requireOpen();
}

std::vector<std::string> ScriptSession::scenarioFacts() const { return scenarioFacts_; }

std::vector<SessionEvent> ScriptSession::events() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return events_;
}

double ScriptSession::time() const { return kernel_.time(); }

std::optional<std::string> ScriptSession::activityState(const std::string& activity) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = stateFacts_.find(activityKey(activity));
  if (it == stateFacts_.end()) return std::nullopt;
  return it->second.second;
}

std::string ScriptSession::activityKey(const std::string& text) {
  return parseFact(withParentheses(text), "activity").tupleString();
}

std::uint64_t ScriptSession::beginWait(WaitCondition condition) {
  for (const std::string& pattern : condition.patterns) kernel_.isTrue(pattern);  // validates
  if (condition.kind == WaitCondition::Kind::ActivityChange)
    condition.activity = activityKey(condition.activity);
  std::lock_guard<std::mutex> lock(mutex_);
  requireOpen();
  Wait wait;
  wait.condition = std::move(condition);
  if (wait.condition.kind == WaitCondition::Kind::ActivityChange) {
    auto seen = seenChanges_.find(wait.condition.activity);
    wait.seenChanges =
        seen != seenChanges_.end() ? seen->second : changesOf(wait.condition.activity);
  }
  wait.status = failure_.empty() ? evaluate(wait) : WaitStatus::Failed;
  const std::uint64_t id = nextWait_++;
  waits_[id] = std::move(wait);
  changed_.notify_all();
  return id;
}

WaitStatus ScriptSession::block(std::uint64_t id, double wallSeconds) {
  std::unique_lock<std::mutex> lock(mutex_);
  auto over = [&] {
    auto it = waits_.find(id);
    return it == waits_.end() || it->second.status != WaitStatus::Pending;
  };
  changed_.wait_for(lock, std::chrono::duration<double>(wallSeconds), over);
  auto it = waits_.find(id);
  return it == waits_.end() ? WaitStatus::Closed : it->second.status;
}

void ScriptSession::endWait(std::uint64_t id) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = waits_.find(id);
  if (it == waits_.end()) return;
  const Wait& wait = it->second;
  if (wait.condition.kind == WaitCondition::Kind::ActivityChange && wait.status == WaitStatus::Done)
    seenChanges_[wait.condition.activity] = changesOf(wait.condition.activity);
  waits_.erase(it);
}

void ScriptSession::noteSeen(const std::string& fact) {
  Fact parsed;
  try {
    parsed = parseFact(fact, "fact");
  } catch (const std::exception&) {
    return;  // a pattern that held in realtime and is gone again: nothing was seen
  }
  if (parsed.symbols.size() < 2 || !relact::isStateName(parsed.symbols.front())) return;
  const std::string key = tupleOf({parsed.symbols.begin() + 1, parsed.symbols.end()});
  std::lock_guard<std::mutex> lock(mutex_);
  seenChanges_[key] = changesOf(key);
}

void ScriptSession::interrupt() { kernel_.requestInterrupt(); }

void ScriptSession::close() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (closing_) return;
    closing_ = true;
    finishAll(WaitStatus::Closed);
    changed_.notify_all();
  }
  if (thread_.joinable()) thread_.join();
  kernel_.shutdown();
  std::lock_guard<std::mutex> lock(mutex_);
  closed_ = true;
  changed_.notify_all();
}

bool ScriptSession::closed() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return closing_ || closed_;
}

std::string ScriptSession::failure() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return failure_;
}

}  // namespace relact::internal
