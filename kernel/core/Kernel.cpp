#include "core/Kernel.h"

#include <sys/prctl.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "common/InputError.h"
#include "core/PlannerActivity.h"
#include "core/ScenarioWarnings.h"
#include "core/WallClock.h"
#include "relational/FactParser.h"
#include "share/FactBridge.h"
#include "world/SimWorld.h"
#include "world/WorldSpec.h"

namespace relact::internal {
namespace fs = std::filesystem;

namespace {

std::string defaultCacheDir() {
  // mkdtemp, not a counter: two copies of the kernel in one process (a test program and the
  // test harness library) would count alike and share, then delete, each other's folder.
  std::string pattern =
      (fs::temp_directory_path() / ("relact-plugins-" + std::to_string(getpid()) + "-XXXXXX"))
          .string();
  if (!mkdtemp(pattern.data())) return pattern.substr(0, pattern.size() - 7) + "-fallback";
  return pattern;
}

}  // namespace

const char* toString(RunOutcome outcome) {
  switch (outcome) {
    case RunOutcome::Goal:
      return "goal reached";
    case RunOutcome::Fail:
      return "fail fact";
    case RunOutcome::Timeout:
      return "timeout";
    case RunOutcome::Quiescent:
      return "nothing left to do";
    case RunOutcome::Interrupted:
      return "interrupted";
    case RunOutcome::Stopped:
      return "stopped";
  }
  return "?";
}

Kernel::Kernel(KernelOptions options)
    : options_(std::move(options)),
      logger_([this] { return time_.load(); }),
      loader_(options_.cacheDir.empty() ? defaultCacheDir() : options_.cacheDir),
      reloader_(loader_, options_.reloadDebounce) {
  logger_.setStream(options_.logStream);
}

Kernel::~Kernel() {
  shutdown();
  std::error_code ignored;
  if (options_.cacheDir.empty()) fs::remove_all(loader_.cacheDir(), ignored);
}

World* Kernel::world() {
  return world_.get();
}

KernelServices Kernel::services() {
  KernelServices s;
  s.state = &state_;
  s.logger = &logger_;
  s.world = world_.get();
  s.time = [this] { return time_.load(); };
  s.inputDir = scenario_.dir;
  s.outputDir = options_.outputDir;
  s.watchdog = &watchdog_;
  return s;
}

void Kernel::warnAboutLikelyMistakes(const std::vector<std::string>& pluginFolders) {
  std::vector<std::string> types;
  for (const ActivityType& t : loader_.types()) types.push_back(t.name);
  scenarioWarnings_ = misplacedPluginFolders(pluginFolders);
  for (std::string& w : unreadActivityLikeFacts(scenario_, types))
    scenarioWarnings_.push_back(std::move(w));
  for (const std::string& w : scenarioWarnings_) logger_.warning("scenario", w);
}

void Kernel::load(const Scenario& scenario) {
  scenario_ = scenario;
  if (scenario_.world) {
    std::unique_ptr<SimWorld> sim = SimWorld::create(*scenario_.world);
    for (const std::string& w : sim->warnings()) logger_.warning("world", w);
    simulation_ = sim.get();
    world_ = std::move(sim);
  }
  std::vector<std::string> folders;
  if (options_.loadBundledPlugins) {
    const char* env = std::getenv("RELACT_PLUGIN_PATH");
    folders.push_back(env && *env ? env : bundledPluginFolder());
  }
  folders.insert(folders.end(), options_.pluginFolders.begin(), options_.pluginFolders.end());
  folders.insert(folders.end(), scenario_.pluginPaths.begin(), scenario_.pluginPaths.end());
  loader_.addBuiltin(plannerActivityFactory());  // before the folders: a plugin cannot take it
  refusals_ = loader_.loadFolders(folders);
  for (const std::string& file : options_.pluginFiles) {
    try {
      loader_.loadFile(file);
    } catch (const PluginError& e) {
      refusals_.push_back(e);
    }
  }
  for (const PluginError& e : refusals_) logger_.warning("plugins", e.what());
  warnAboutLikelyMistakes(folders);
  if (options_.watchPlugins) {
    std::vector<std::string> files;
    for (const auto& [file, types] : loader_.files()) files.push_back(file);
    std::vector<std::string> existing;  // a missing folder is refused above already
    std::error_code ec;
    for (const std::string& f : folders)
      if (fs::is_directory(f, ec)) existing.push_back(f);
    for (const std::string& problem : reloader_.watch(files, existing))
      logger_.warning("plugins", problem);
  }
  for (const std::string& type : scenario_.isolate)
    if (!loader_.find(type))
      logger_.warning("plugins", scenario_.file + ": plugins.isolate names '" + type +
                                     "', which no loaded plugin provides");
  watchdog_.setBudget(scenario_.kernel.stepBudget > 0 ? scenario_.kernel.stepBudget : dt());
  chainer_ = std::make_unique<ForwardChainer>(scenario_.rules, scenario_.kernel.maxChainIterations);
  eventFired_.assign(scenario_.events.size(), false);
  eventArmedAt_.assign(scenario_.events.size(), -1.0);
  for (const Fact& f : scenario_.rules.facts()) state_.apply(f);  // facts in rule files
  for (const Fact& f : scenario_.facts) state_.apply(f);
  for (const auto& [action, activity] : scenario_.planningActions) {  // read by the Planner
    Fact f{{"planning_action", action}, {}, std::nullopt, false};
    f.params.set("activity", activity);
    state_.apply(f);
  }
  settle();
}

void Kernel::addFact(const std::string& text) {
  state_.apply(parseFact(text, "addFact"));
}

bool Kernel::isTrue(const std::string& text) const {
  return state_.matches(parseFact(withParentheses(text), "isTrue").symbols);
}

std::vector<std::string> Kernel::query(const std::string& pattern) const {
  return state_.query(parseFact(withParentheses(pattern), "query").symbols);
}

void Kernel::tick() {
  changedThisTick_ = false;
  handleInterrupts();
  if (quitRequested_) return;
  handleReloads();
  waitForWorkersInLockstep();
  advanceClock();
  advanceWorld();
  fireScriptedEvents();
  exchangeSharedFacts();
  settle();  // facts added since the last tick start their activities before the step
  stepActivities();
  settle();
  retryZombies();
  flushSharedFacts();
  for (const auto& listener : tickListeners_) listener();
}

void Kernel::advanceClock() {
  ++tickCount_;
  double t = static_cast<double>(tickCount_) * dt();
  if (scenario_.kernel.clock == ClockMode::Realtime) {
    if (tickCount_ == 1) {
      wallStart_ = wallSeconds() - dt();
      // The default timer slack (50 µs) is added to every sleep of the spinner's thread.
      prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
    }
    double deadline = wallStart_ + t;
    double now = wallSeconds();
    if (now < deadline) std::this_thread::sleep_for(std::chrono::duration<double>(deadline - now));
    stats_.record(std::max(0.0, wallSeconds() - deadline));
  }
  time_.store(t);
}

void Kernel::advanceWorld() {
  if (!simulation_ || worldFailed_) return;
  try {
    simulation_->advanceTo(time_.load());
  } catch (const std::exception& e) {
    // A simulation that diverged (Simbody throws on NaN) stops; the kernel and the activities
    // go on, and a strategy sees (error world).
    worldFailed_ = true;
    std::string message = std::string("the simulation failed and stopped: ") + e.what();
    logger_.error("world", message);
    Fact fact;
    fact.symbols = {"error", "world"};
    fact.params.set("msg", message.substr(0, message.find('\n')));
    state_.apply(fact);
  }
}

void Kernel::waitForWorkersInLockstep() {
  // In lockstep, simulated time stands still while a worker computes, so that the event log
  // does not depend on how fast the machine is. A worker that runs past its budget of wall time
  // (kernel.worker_wait) is treated as a background job and no longer waited for.
  if (scenario_.kernel.clock != ClockMode::Lockstep) return;
  double budget = scenario_.kernel.workerWait;
  while (interruptRequests_.load() == 0) {
    bool waiting = false;
    for (const auto& [key, host] : hosts_)
      waiting = waiting || (host->workerRunning() && host->lockstepWait < budget);
    if (!waiting) return;
    double before = wallSeconds();
    std::this_thread::sleep_for(std::chrono::microseconds(100));
    double waited = wallSeconds() - before;
    for (const auto& [key, host] : hosts_)
      if (host->workerRunning()) host->lockstepWait += waited;
  }
}

void Kernel::fireScriptedEvents() {
  double t = time_.load();
  for (std::size_t i = 0; i < scenario_.events.size(); ++i) {
    if (eventFired_[i]) continue;
    const ScriptedEvent& e = scenario_.events[i];
    if (e.when && eventArmedAt_[i] < 0 && state_.matches(e.when->symbols)) eventArmedAt_[i] = t;
    double due = e.at ? *e.at : (eventArmedAt_[i] >= 0 ? eventArmedAt_[i] + e.after : -1);
    if (due < 0 || t + 1e-9 < due) continue;
    eventFired_[i] = true;
    if (e.fact) {
      state_.apply(*e.fact);
    } else if (!world_) {
      logger_.error("events", scenario_.file + ":" + std::to_string(e.line) + ": cannot move '" +
                                  e.moveObject + "': the scenario has no world");
    } else {
      try {
        simulation_->moveObject(e.moveObject, e.to);
        logger_.info("events", "moved " + e.moveObject);
      } catch (const std::exception& ex) {
        logger_.error("events", scenario_.file + ":" + std::to_string(e.line) + ": " + ex.what());
      }
    }
  }
}

void Kernel::stepActivities() {
  double step = dt();
  for (const std::string& key : startOrder_) {
    auto it = hosts_.find(key);
    if (it != hosts_.end()) it->second->step(step);
  }
}

void Kernel::settle() {
  // Rules, then activities reacting to the changes, until nothing changes (bounded: a rule set
  // and activities that keep starting each other are reported, not looped on forever).
  for (int round = 0; round < 100; ++round) {
    ChainResult chained = state_.chain(*chainer_);
    if (!chained.error.empty() && !chainErrorReported_) {
      logger_.error("rules", chained.error);
      chainErrorReported_ = true;
    }
    std::vector<StateChange> changes = state_.takeChanges();
    if (changes.empty()) return;
    changedThisTick_ = true;
    for (const StateChange& change : changes) {
      publish(change);
      react(change);
    }
  }
  logger_.error("kernel", "facts did not settle within 100 rounds in one tick");
}

void Kernel::publish(const StateChange& change) {
  // text() and predicate() read the event's symbol ids: a rule run that derives 10^5 facts does
  // not build a Fact for each of them.
  FactEvent event{time_.load(), change.op, change.fact.text()};
  for (const FactListener& listener : listeners_) listener(event);
  if (share_) shareChange(change);
  if (change.op != ChangeOp::Add) return;
  if (scenario_.goal && matches(change.fact, *scenario_.goal)) goalSeen_ = true;
  if (failSeen_.empty())
    for (const Fact& pattern : scenario_.fail)
      if (matches(change.fact, pattern)) failSeen_ = event.fact;
}

bool Kernel::matches(const ChangedFact& fact, const Fact& pattern) const {
  if (pattern.symbols.empty()) return false;
  const std::string& head = pattern.symbols.front();
  if (head != "_" && head[0] != '?' && head != fact.predicate()) return false;
  const Fact& f = fact.get();
  if (pattern.symbols.size() != f.symbols.size()) return false;
  for (std::size_t i = 0; i < pattern.symbols.size(); ++i) {
    const std::string& p = pattern.symbols[i];
    if (p != "_" && p[0] != '?' && p != f.symbols[i]) return false;
  }
  return true;
}

void Kernel::react(const StateChange& change) {
  if (!loader_.find(change.fact.predicate())) return;
  const Fact& fact = change.fact;
  std::string key = fact.tupleString();
  if (change.op == ChangeOp::Remove) {
    stopActivity(key);
    return;
  }
  if (hosts_.count(key)) stopActivity(key);  // new parameters: a new request
  startActivity(fact);
}

void Kernel::startActivity(const Fact& fact) {
  const ActivityType* type = loader_.find(fact.symbols.front());
  KernelServices s = services();
  s.placement = placementFor(type->name);
  auto host = std::make_unique<ActivityHost>(s, fact, *type);
  ActivityHost* raw = host.get();
  hosts_[raw->key()] = std::move(host);
  startOrder_.push_back(raw->key());
  raw->start();
}

void Kernel::stopActivity(const std::string& key) {
  auto it = hosts_.find(key);
  if (it == hosts_.end()) return;
  std::unique_ptr<ActivityHost> host = std::move(it->second);
  hosts_.erase(it);
  startOrder_.erase(std::find(startOrder_.begin(), startOrder_.end(), key));
  if (!host->stop(options_.workerStopTimeout)) {
    logger_.error(key, "the worker did not stop within " +
                           formatNumber(options_.workerStopTimeout) +
                           " s; its library stays loaded until it does");
    zombies_.push_back(std::move(host));
  }
}

void Kernel::retryZombies() {
  for (auto it = zombies_.begin(); it != zombies_.end();)
    it = (*it)->tryDestroy(0.0) ? zombies_.erase(it) : std::next(it);
}

void Kernel::handleInterrupts() {
  int pending = interruptRequests_.exchange(0);
  if (pending == 0) return;
  interruptsHandled_.fetch_add(1);
  double now = wallSeconds();
  if (pending > 1 || now - lastInterruptWall_ < 2.0) {
    logger_.info("kernel", "second interrupt within 2 s: shutting down");
    quitRequested_ = true;
    return;
  }
  lastInterruptWall_ = now;
  logger_.info("kernel", "interrupt: calling interruptHandler(2) of " +
                             std::to_string(hosts_.size()) +
                             (hosts_.size() == 1 ? " activity" : " activities") +
                             " (again within 2 s quits)");
  for (const std::string& key : std::vector<std::string>(startOrder_)) {
    auto it = hosts_.find(key);
    if (it != hosts_.end()) it->second->interrupt(SIGINT);
  }
  settle();
}

RunResult Kernel::run(double timeout, bool untilStopped) {
  startWatchdog();
  RunResult result;
  auto pendingEvents = [this] {
    return std::find(eventFired_.begin(), eventFired_.end(), false) != eventFired_.end();
  };
  while (true) {
    handleInterrupts();
    if (quitRequested_) {
      result = {RunOutcome::Interrupted, "interrupted twice", time()};
      break;
    }
    if (stopRequested_.exchange(false)) {
      result = {RunOutcome::Stopped, "stop requested", time()};
      break;
    }
    if (goalSeen_) {
      result = {RunOutcome::Goal, toString(*scenario_.goal), time()};
      break;
    }
    if (!failSeen_.empty()) {
      result = {RunOutcome::Fail, failSeen_, time()};
      break;
    }
    if (timeout > 0 && time() >= timeout - 1e-9) {
      result = {RunOutcome::Timeout, "no goal after " + formatNumber(timeout) + " s", time()};
      break;
    }
    if (!untilStopped && !scenario_.goal && hosts_.empty() && !pendingEvents() &&
        !changedThisTick_ && tickCount_ > 0) {
      result = {RunOutcome::Quiescent, "no activity, event or change left", time()};
      break;
    }
    tick();
  }
  result.time = time();
  return result;
}

void Kernel::shutdown() {
  while (!startOrder_.empty()) stopActivity(startOrder_.back());
  for (auto& zombie : zombies_) {
    // A worker that never stops still runs code from its library: leak both rather than crash.
    if (!zombie->tryDestroy(options_.workerStopTimeout)) {
      logger_.error(zombie->key(), "worker still running at shutdown; leaving it loaded");
      zombie.release();
    }
  }
  zombies_.clear();
  stopSharing();
  workers_.reset();  // the worker processes quit (a later activity starts a fresh one)
}

}  // namespace relact::internal
