#include "core/Kernel.h"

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
#include "relational/FactPattern.h"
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

Kernel::Kernel(KernelOptions options)
    : options_(std::move(options)),
      logger_([this] { return clock_.time(); }),
      loader_(options_.cacheDir.empty() ? defaultCacheDir() : options_.cacheDir),
      activities_(logger_, options_.workerStopTimeout,
                  [this](const ActivityType& type) { return servicesFor(type); }),
      reloads_(loader_, activities_, state_, logger_, options_.reloadDebounce,
               options_.workerStopTimeout) {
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
  s.time = [this] { return clock_.time(); };
  s.inputDir = scenario_.dir;
  s.outputDir = options_.outputDir;
  s.watchdog = &watchdog_;
  return s;
}

KernelServices Kernel::servicesFor(const ActivityType& type) {
  KernelServices s = services();
  s.placement = placementFor(type.name);
  return s;
}

void Kernel::load(const Scenario& scenario) {
  scenario_ = scenario;
  clock_.configure(scenario_.kernel.rateHz, scenario_.kernel.clock);
  clock_.configureRealtime(scenario_.kernel.realtime, &logger_);
  if (scenario_.world) {
    std::unique_ptr<SimWorld> sim = SimWorld::create(*scenario_.world);
    for (const std::string& w : sim->warnings()) logger_.warning("world", w);
    simulation_ = sim.get();
    world_ = std::move(sim);
  }
  loadPlugins();
  watchdog_.setBudget(scenario_.kernel.stepBudget > 0 ? scenario_.kernel.stepBudget : dt());
  chainer_ = std::make_unique<ForwardChainer>(scenario_.rules, scenario_.kernel.maxChainIterations);
  events_.schedule(scenario_.events, scenario_.file, simulation_);
  monitor_.expect(scenario_.goal, scenario_.fail);
  sharing_.configure(scenario_.share, scenario_.kernel.clock == ClockMode::Lockstep);
  applyInitialFacts();
  guardExit();  // the initial facts' activities start now: exit() in their configure too
  settle();
}

std::vector<std::string> Kernel::pluginFolders() const {
  std::vector<std::string> folders;
  if (options_.loadBundledPlugins) {
    const char* env = std::getenv("RELACT_PLUGIN_PATH");
    folders.push_back(env && *env ? env : bundledPluginFolder());
  }
  folders.insert(folders.end(), options_.pluginFolders.begin(), options_.pluginFolders.end());
  folders.insert(folders.end(), scenario_.pluginPaths.begin(), scenario_.pluginPaths.end());
  return folders;
}

void Kernel::loadPlugins() {
  std::vector<std::string> folders = pluginFolders();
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
  if (options_.watchPlugins) watchPlugins(folders);
  warnAboutUnknownIsolatedTypes();
}

void Kernel::watchPlugins(const std::vector<std::string>& folders) {
  std::vector<std::string> files;
  for (const auto& [file, types] : loader_.files()) files.push_back(file);
  std::vector<std::string> existing;  // a missing folder is refused above already
  std::error_code ec;
  for (const std::string& f : folders)
    if (fs::is_directory(f, ec)) existing.push_back(f);
  for (const std::string& problem : reloads_.watch(files, existing))
    logger_.warning("plugins", problem);
}

void Kernel::warnAboutLikelyMistakes(const std::vector<std::string>& pluginFolders) {
  std::vector<std::string> types;
  for (const ActivityType& t : loader_.types()) types.push_back(t.name);
  scenarioWarnings_ = misplacedPluginFolders(pluginFolders);
  for (std::string& w : unreadActivityLikeFacts(scenario_, types))
    scenarioWarnings_.push_back(std::move(w));
  for (const std::string& w : scenarioWarnings_) logger_.warning("scenario", w);
}

void Kernel::warnAboutUnknownIsolatedTypes() {
  for (const std::string& type : scenario_.isolate)
    if (!loader_.find(type))
      logger_.warning("plugins", scenario_.file + ": plugins.isolate names '" + type +
                                     "', which no loaded plugin provides");
}

void Kernel::applyInitialFacts() {
  for (const Fact& f : scenario_.rules.facts()) state_.apply(f);  // facts in rule files
  state_.withExclusive([this](RelationalState& s) { scenario_.facts.applyTo(s); });  // no Fact each
  for (const auto& [action, activity] : scenario_.planningActions) {  // read by the Planner
    Fact f{{"planning_action", action}, {}, std::nullopt, false};
    f.params.set("activity", activity);
    state_.apply(f);
  }
}

void Kernel::addFact(const std::string& text) {
  state_.apply(parseFact(text, "addFact"));
}

bool Kernel::isTrue(const std::string& text) const {
  return state_.matches(FactPattern::parse(withParentheses(text), "isTrue"));
}

std::vector<std::string> Kernel::query(const std::string& pattern) const {
  return state_.query(FactPattern::parse(withParentheses(pattern), "query"));
}

void Kernel::tick() {
  changedThisTick_ = false;
  if (workers_) workers_->announceTick();  // isolated activities get ready for their steps
  handleInterrupts();
  if (interrupts_.quitRequested()) return;
  reloads_.handle();
  waitForWorkersInLockstep();
  clock_.advance();
  reportTickLateness();
  advanceWorld();
  events_.fireDue(time());
  sharing_.exchange();
  settle();  // facts added since the last tick start their activities before the step
  stepActivities();
  settle();
  activities_.retryZombies();
  sharing_.flush();
  for (const auto& listener : tickListeners_) listener();
}

void Kernel::advanceWorld() {
  if (!simulation_ || worldFailed_) return;
  try {
    simulation_->advanceTo(time());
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
  const double budget = scenario_.kernel.workerWait;
  while (interrupts_.pending() == 0 && activities_.workerWithinWait(budget)) {
    double before = wallSeconds();
    std::this_thread::sleep_for(std::chrono::microseconds(100));
    activities_.chargeWait(wallSeconds() - before);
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
  FactEvent event{time(), change.op, change.fact.text()};
  for (const FactListener& listener : listeners_) listener(event);
  sharing_.publish(change);
  if (change.op == ChangeOp::Add) monitor_.observe(change.fact);
}

void Kernel::react(const StateChange& change) {
  if (!loader_.find(change.fact.predicate())) return;
  const Fact& fact = change.fact;
  std::string key = fact.tupleString();
  if (change.op == ChangeOp::Remove) {
    activities_.stop(key);
    return;
  }
  if (activities_.contains(key)) activities_.stop(key);  // new parameters: a new request
  startActivity(fact);
}

void Kernel::startActivity(const Fact& fact) {
  activities_.start(fact, *loader_.find(fact.symbols.front()));
}

void Kernel::handleInterrupts() {
  switch (interrupts_.take(wallSeconds())) {
    case InterruptRequests::Action::None:
      return;
    case InterruptRequests::Action::Quit:
      logger_.info("kernel", "second interrupt within 2 s: shutting down");
      return;
    case InterruptRequests::Action::Interrupt:
      break;
  }
  const std::size_t n = activities_.size();
  logger_.info("kernel", "interrupt: calling interruptHandler(2) of " + std::to_string(n) +
                             (n == 1 ? " activity" : " activities") + " (again within 2 s quits)");
  activities_.interrupt(SIGINT);
  settle();
}

bool Kernel::idle() const {
  return activities_.empty() && !events_.pending() && !changedThisTick_ && ticks() > 0;
}

RunResult Kernel::run(double timeout) {
  startWatchdog();
  while (true) {
    handleInterrupts();
    RunProgress progress{time(), interrupts_.quitRequested(), idle()};
    if (std::optional<RunResult> result = monitor_.verdict(progress, timeout)) return *result;
    tick();
  }
}

void Kernel::shutdown() {
  logTickLatenessSummary();
  activities_.stopAll();
  sharing_.stop();
  workers_.reset();  // the worker processes quit (a later activity starts a fresh one)
}

}  // namespace relact::internal
