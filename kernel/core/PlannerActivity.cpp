#include "core/PlannerActivity.h"

#include <algorithm>
#include <cmath>

#include "common/InputError.h"
#include "planning/DomainReader.h"
#include "relact/State.h"
#include "relational/FactParser.h"
#include "relational/FactPattern.h"

namespace relact::internal {

namespace {

/// Forces the first sampled outcome (the termination rule of the action the robot finished) to
/// `forced` (-1: the last block), samples any later ones.
class ForcedChance : public Chance {
 public:
  ForcedChance(int forced, Random& random) : forced_(forced), random_(random) {}
  std::uint32_t choose(const std::vector<double>& p) override {
    if (used_) return random_.choose(p);
    used_ = true;
    return forced_ < 0 ? static_cast<std::uint32_t>(p.size() - 1)
                       : std::min<std::uint32_t>(forced_, p.size() - 1);
  }
  double duration(const DurationModel& model, double mean) override {
    return random_.duration(model, mean);
  }

 private:
  int forced_;
  bool used_ = false;
  RandomChance random_;
};

std::string typeName(const relact::ParamValue& v) {
  if (std::holds_alternative<double>(v)) return "number";
  if (std::holds_alternative<std::string>(v)) return "string";
  if (std::holds_alternative<bool>(v)) return "boolean";
  return "array";
}

}  // namespace

void PlannerActivity::readParameters() {
  static const std::map<std::string, std::string> kKnown = {
      {"domain", "string"}, {"solver", "string"}, {"budget_ms", "number"},
      {"rollouts", "number"}, {"seed", "number"}, {"prior_weight", "number"}};
  for (const auto& [key, value] : params.values()) {
    auto it = kKnown.find(key);
    if (it == kKnown.end())
      throw relact::ActivityException(
          "Planner: unknown parameter '" + key + "' (given " + toString(value) +
          "; known: domain, solver, budget_ms, rollouts, seed, prior_weight)");
    if (typeName(value) != it->second)
      throw relact::ActivityException("Planner: parameter '" + key + "' must be a " + it->second +
                                      ", not the " + typeName(value) + " " + toString(value));
  }
  if (!params.has("domain"))
    throw relact::ActivityException("Planner: parameter 'domain' (the .g file) is missing");
  options_.kind = params.stringOr("solver", "mcts");
  if (options_.kind != "mcts" && options_.kind != "mc" && options_.kind != "exact")
    throw relact::ActivityException("Planner: parameter 'solver' must be mcts, mc or exact, not " +
                                    options_.kind);
  options_.budgetMs = params.numberOr("budget_ms", 0);
  double rollouts = params.numberOr("rollouts", 300);
  double seed = params.numberOr("seed", 1);
  priorWeight_ = params.numberOr("prior_weight", 2);
  if (options_.budgetMs < 0 || rollouts < 1 || rollouts != std::floor(rollouts) || seed < 0 ||
      !(priorWeight_ > 0))
    throw relact::ActivityException(
        "Planner: budget_ms must be >= 0, rollouts a whole number >= 1, seed >= 0 and "
        "prior_weight > 0");
  options_.rollouts = static_cast<int>(rollouts);
  options_.seed = static_cast<std::uint64_t>(seed);
  random_.reseed(options_.seed * 7919 + 1);
}

void PlannerActivity::readActionMap() {
  // The kernel puts the scenario's planning.actions into the state as facts.
  const char* pattern = "(planning_action ?action)";
  const FactPattern action = FactPattern::parse(pattern);
  for (const std::string& text : query(pattern)) {
    Fact f = parseFact(text);
    std::optional<PatternBindings> bound = action.match(f);
    if (bound && f.params.string("activity"))
      actions_[bound->front().second] = *f.params.string("activity");
  }
}

void PlannerActivity::configure() {
  readParameters();
  std::string path = inputPath(*params.string("domain"));
  try {
    domain_ = std::make_shared<Domain>(loadDomain(path));
  } catch (const InputError& e) {
    throw relact::FileException(std::string("Planner: ") + e.what());
  }
  simulator_ = std::make_unique<RapSimulator>(domain_);
  try {
    solver_ = makeSolver(*simulator_, options_);
  } catch (const std::exception& e) {
    throw relact::ActivityException(std::string("Planner: ") + e.what());
  }
  readActionMap();
  for (const DomainRule& rule : domain_->worldRules) {
    counts_.emplace_back();
    for (double p : rule.probabilities) counts_.back().push_back(priorWeight_ * p);
  }
  RandomChance chance(random_);
  state_ = simulator_->initialState(chance);
  mirror();
  startMappedActions();
}

std::string PlannerActivity::textOf(const StateEntry& entry) const {
  return simulator_->atomText(entry.atom, &entry);
}

void PlannerActivity::mirror() {
  std::map<std::string, std::string> now;
  for (const StateEntry& e : state_.entries) now[simulator_->atomText(e.atom)] = textOf(e);
  for (const auto& [tuple, text] : mirrored_)
    if (!now.count(tuple)) removeFact(tuple);
  for (const auto& [tuple, text] : now) {
    auto it = mirrored_.find(tuple);
    if (it == mirrored_.end() || it->second != text) setFact(text);
  }
  mirrored_ = std::move(now);
}

void PlannerActivity::startMappedActions() {
  for (const StateEntry& e : state_.entries) {
    if (!e.hasValue() || running_.count(e.atom) || remaining_.count(e.atom)) continue;
    const AtomTable& atoms = simulator_->atoms();
    const SymbolId* ids = atoms.ids(e.atom);
    auto mapped = actions_.find(domain_->name(ids[0]));
    if (mapped == actions_.end()) {
      remaining_[e.atom] = e.value;  // simulated: its time passes with the kernel's
      continue;
    }
    std::string activity = mapped->second;
    for (std::uint32_t i = atoms.arity(e.atom) - 1; i >= 1; --i) {
      std::string placeholder = "$" + std::to_string(i);
      for (std::size_t at; (at = activity.find(placeholder)) != std::string::npos;)
        activity.replace(at, placeholder.size(), domain_->name(ids[i]));
    }
    Fact fact = parseFact(activity);
    std::string tuple = fact.tupleString();
    running_[e.atom] = {activity, tuple.substr(1, tuple.size() - 2)};
    setFact(activity);
  }
}

void PlannerActivity::updatePosterior(const std::vector<Observation>& observations) {
  for (const Observation& o : observations) {
    if (o.decisionRule) continue;
    counts_[o.rule][o.outcome] += 1;
    double total = 0;
    for (double c : counts_[o.rule]) total += c;
    std::vector<double> p;
    for (double c : counts_[o.rule]) p.push_back(c / total);
    simulator_->setOutcomeProbabilities(o.rule, p);
    std::string counts = "[", mean = "[";
    for (std::size_t i = 0; i < p.size(); ++i) {
      counts += (i ? ", " : "") + formatNumber(counts_[o.rule][i]);
      mean += (i ? ", " : "") + formatNumber(std::round(p[i] * 1e4) / 1e4);
    }
    setFact("(outcomes " + domain_->worldRules[o.rule].name + "){ counts=" + counts + "] p=" +
            mean + "] }");
  }
}

void PlannerActivity::terminate(AtomId go, int forcedOutcome) {
  state_.erase(go);
  std::vector<SymbolId> ids{domain_->terminate};
  const SymbolId* args = simulator_->atoms().ids(go);
  ids.insert(ids.end(), args, args + simulator_->atoms().arity(go));
  state_.set(simulator_->atoms().intern(ids.data(), static_cast<std::uint32_t>(ids.size())), 0, 0,
             false);
  std::vector<Observation> observations;
  if (forcedOutcome == 0 || forcedOutcome == -1) {
    ForcedChance chance(forcedOutcome, random_);
    simulator_->chain(state_, chance, &observations);
    // Only what the robot showed counts as evidence: the forced termination outcome.
    if (!observations.empty()) observations.resize(1);
    updatePosterior(observations);
  } else {
    RandomChance chance(random_);
    simulator_->chain(state_, chance, nullptr);
  }
  waiting_ = false;
}

void PlannerActivity::decide() {
  SymbolId quit = domain_->quit;
  for (int guard = 0; guard < 100 && !waiting_; ++guard) {
    AtomId quitAtom = simulator_->atoms().find(&quit, 1);
    if (quitAtom != kNoAtom && state_.find(quitAtom)) {
      done_ = true;
      changeState(relact::CONV);
      return;
    }
    if (taken_ >= domain_->parameters.maxHorizon)
      throw relact::ActivityException("Planner: maxHorizon (" +
                                      std::to_string(domain_->parameters.maxHorizon) +
                                      ") decisions taken without reaching QUIT");
    // The solver sees the true times-to-go of what runs.
    for (StateEntry& e : state_.entries)
      if (auto it = remaining_.find(e.atom); it != remaining_.end())
        e.value = snapTime(std::max(1e-3, it->second));
    std::vector<Decision> decisions, next;
    simulator_->decisions(state_, decisions);
    if (decisions.empty()) {
      if (running_.empty() && remaining_.empty())
        throw relact::ActivityException("Planner: a dead end: no decision applies and nothing runs");
      waiting_ = true;
      return;
    }
    const Decision& d = decisions[solver_->choose(state_, taken_, decisions)];
    ++taken_;
    if (!decisionFact_.empty()) removeFact(decisionFact_);
    std::string name = simulator_->decisionName(d);
    decisionFact_ = "(decision " + name + ")";
    setFact(decisionFact_);
    log("decision " + std::to_string(taken_) + ": " + name);
    if (d.isWait()) {
      waiting_ = true;
    } else {
      RandomChance chance(random_);
      simulator_->step(state_, d, chance, taken_ - 1, next);
    }
    mirror();
    startMappedActions();
  }
}

void PlannerActivity::activitySpinnerStep(double dt) {
  if (done_ || statenum == relact::ABORT) return;
  bool changed = false;
  for (auto it = running_.begin(); it != running_.end();) {
    const std::string& t = it->second.tuple;
    int outcome = isTrue("(" + relact::stateName(relact::CONV) + " " + t + ")") ? 0 : -2;
    for (int state = relact::CONFIGURE; state <= relact::MOVEERR && outcome == -2; ++state)
      if (relact::isFailureState(state) && isTrue("(" + relact::stateName(state) + " " + t + ")"))
        outcome = -1;
    if (outcome == -2) {
      ++it;
      continue;
    }
    AtomId go = it->first;
    removeFact(it->second.activity);
    it = running_.erase(it);
    terminate(go, outcome);
    changed = true;
  }
  for (auto it = remaining_.begin(); it != remaining_.end();) {
    it->second -= dt;
    if (it->second > 1e-9) {
      ++it;
      continue;
    }
    AtomId go = it->first;
    it = remaining_.erase(it);
    terminate(go, -2);
    changed = true;
  }
  if (changed || !waiting_) {
    if (changed) {
      mirror();
      startMappedActions();
    }
    decide();
  }
}

PlannerActivity::~PlannerActivity() {
  // The term operator of the actions this planner started.
  for (const auto& [go, running] : running_) {
    try {
      removeFact(running.activity);
    } catch (...) {
    }
  }
}

const ActivityFactory* plannerActivityFactory() {
  static const ActivityFactory factory{SDK_ABI_VERSION, "Planner",
                                       &createInstance<PlannerActivity>};
  return &factory;
}

}  // namespace relact::internal
