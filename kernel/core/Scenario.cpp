#include "core/Scenario.h"

#include <filesystem>

#include "core/ShareSection.h"
#include "core/YamlReader.h"
#include "relational/FactParser.h"
#include "relational/RuleParser.h"

namespace relact::internal {
namespace fs = std::filesystem;

namespace {

class ScenarioReader {
 public:
  explicit ScenarioReader(const std::string& file) : yaml_(file) {}

  Scenario read() {
    Scenario s;
    s.file = yaml_.file();
    s.dir = fs::absolute(fs::path(s.file)).parent_path().string();
    YAML::Node root = yaml_.loadFile();
    if (root.IsNull()) yaml_.fail(root, "the scenario is empty");
    yaml_.checkKeys(root, "the scenario",
                    {"name", "world", "kernel", "plugins", "facts", "rules_files", "rules",
                     "events", "goal", "fail", "planning", "share"});
    if (root["name"]) s.name = yaml_.string(root["name"], "name");
    if (root["world"]) s.world = root["world"];
    if (root["kernel"]) s.kernel = readKernel(root["kernel"]);
    if (root["plugins"]) s.pluginPaths = readPlugins(root["plugins"], s.dir);
    if (root["plugins"] && root["plugins"]["isolate"])
      s.isolate = yaml_.strings(root["plugins"]["isolate"], "plugins.isolate");
    if (root["facts"]) s.facts = readFacts(root["facts"], "facts");
    if (root["rules_files"])
      for (const std::string& f : yaml_.strings(root["rules_files"], "rules_files"))
        s.rules.append(loadRuleFile(resolve(s.dir, f)));
    if (root["rules"]) s.rules.append(parseRulesYaml(root["rules"], yaml_.file()));
    if (root["events"]) s.events = readEvents(root["events"]);
    if (root["goal"]) s.goal = fact(root["goal"], "goal");
    if (root["fail"]) s.fail = readFacts(root["fail"], "fail");
    if (root["planning"]) s.planningActions = readPlanning(root["planning"]);
    if (root["share"]) s.share = readShareSection(yaml_, root["share"], s.name);
    return s;
  }

 private:
  static std::string resolve(const std::string& dir, const std::string& path) {
    fs::path p(path);
    return p.is_absolute() ? p.string() : (fs::path(dir) / p).lexically_normal().string();
  }

  std::map<std::string, std::string> readPlanning(const YAML::Node& node) {
    yaml_.checkKeys(node, "planning", {"actions"});
    std::map<std::string, std::string> actions;
    if (!node["actions"]) return actions;
    yaml_.expectMap(node["actions"], "planning.actions");
    for (const auto& entry : node["actions"]) {
      std::string action = yaml_.string(entry.first, "planning.actions key");
      std::string what = "planning.actions." + action;
      fact(entry.second, what);  // a template must read as a fact ($1 is a symbol)
      actions[action] = yaml_.string(entry.second, what);
    }
    return actions;
  }

  KernelSettings readKernel(const YAML::Node& node) {
    yaml_.checkKeys(node, "kernel", {"rate_hz", "clock", "timeout", "max_chain_iterations", "worker_wait",
                                     "step_budget", "step_timeout", "worker_memory_mb"});
    KernelSettings k;
    if (node["rate_hz"]) {
      k.rateHz = yaml_.number(node["rate_hz"], "kernel.rate_hz");
      if (!(k.rateHz > 0 && k.rateHz <= 100000)) yaml_.fail(node["rate_hz"], "kernel.rate_hz must be in (0, 100000]");
    }
    if (node["clock"]) {
      std::string c = yaml_.string(node["clock"], "kernel.clock");
      if (c == "lockstep") k.clock = ClockMode::Lockstep;
      else if (c == "realtime") k.clock = ClockMode::Realtime;
      else yaml_.fail(node["clock"], "kernel.clock must be 'lockstep' or 'realtime', not '" + c + "'");
    }
    if (node["timeout"]) k.timeout = yaml_.number(node["timeout"], "kernel.timeout");
    if (node["max_chain_iterations"]) {
      const double n = yaml_.number(node["max_chain_iterations"], "kernel.max_chain_iterations");
      // Checked before the conversion: a double outside int's range does not convert.
      if (!(n >= 1 && n <= 1e9) || n != static_cast<int>(n))
        yaml_.fail(node["max_chain_iterations"],
                   "kernel.max_chain_iterations must be an integer in [1, 1000000000]");
      k.maxChainIterations = static_cast<int>(n);
    }
    if (node["worker_wait"]) k.workerWait = yaml_.number(node["worker_wait"], "kernel.worker_wait");
    if (node["step_budget"]) k.stepBudget = yaml_.number(node["step_budget"], "kernel.step_budget");
    if (node["step_timeout"]) {
      k.stepTimeout = yaml_.number(node["step_timeout"], "kernel.step_timeout");
      if (!(k.stepTimeout > 0)) yaml_.fail(node["step_timeout"], "kernel.step_timeout must be > 0 (wall seconds)");
    }
    if (node["worker_memory_mb"])
      k.workerMemoryMb = yaml_.number(node["worker_memory_mb"], "kernel.worker_memory_mb");
    return k;
  }

  std::vector<std::string> readPlugins(const YAML::Node& node, const std::string& dir) {
    yaml_.checkKeys(node, "plugins", {"path", "isolate"});
    std::vector<std::string> out;
    if (node["path"])
      for (const std::string& p : yaml_.strings(node["path"], "plugins.path"))
        out.push_back(resolve(dir, p));
    return out;
  }

  Fact fact(const YAML::Node& node, const std::string& what) {
    std::string text = yaml_.string(node, what);
    try {
      return parseFact(text, yaml_.file());
    } catch (const InputError& e) {
      yaml_.fail(node, what + ": " + e.message());
    }
  }

  std::vector<Fact> readFacts(const YAML::Node& node, const std::string& what) {
    std::vector<Fact> out;
    if (node.IsScalar()) return {fact(node, what)};
    yaml_.expectSequence(node, what);
    for (const auto& item : node) out.push_back(fact(item, "an entry of " + what));
    return out;
  }

  std::vector<ScriptedEvent> readEvents(const YAML::Node& node) {
    yaml_.expectSequence(node, "events");
    std::vector<ScriptedEvent> out;
    for (const auto& item : node) out.push_back(readEvent(item));
    return out;
  }

  ScriptedEvent readEvent(const YAML::Node& node) {
    yaml_.checkKeys(node, "an event", {"at", "when", "after", "move", "to", "add", "remove"});
    ScriptedEvent e;
    e.line = node.Mark().line + 1;
    if (node["at"]) e.at = yaml_.number(node["at"], "event.at");
    if (node["when"]) e.when = fact(node["when"], "event.when");
    if (node["after"]) e.after = yaml_.number(node["after"], "event.after");
    if (e.at.has_value() == e.when.has_value())
      yaml_.fail(node, "an event needs exactly one of 'at' or 'when'");
    int actions = 0;
    if (node["move"]) {
      e.moveObject = yaml_.string(node["move"], "event.move");
      if (!node["to"]) yaml_.fail(node, "event.move needs 'to: [x, y, z]'");
      std::vector<double> to = yaml_.numbers(node["to"], "event.to");
      if (to.size() != 3) yaml_.fail(node["to"], "event.to must have 3 numbers");
      e.to = Eigen::Vector3d(to[0], to[1], to[2]);
      ++actions;
    }
    if (node["add"]) {
      e.fact = fact(node["add"], "event.add");
      ++actions;
    }
    if (node["remove"]) {
      e.fact = fact(node["remove"], "event.remove");
      e.fact->negated = true;
      ++actions;
    }
    if (actions != 1) yaml_.fail(node, "an event needs exactly one of 'move', 'add' or 'remove'");
    return e;
  }

  YamlReader yaml_;
};

}  // namespace

Scenario loadScenario(const std::string& file) {
  if (!fs::exists(file)) throw InputError(file, 0, 0, "no such scenario file");
  return ScenarioReader(file).read();
}

}  // namespace relact::internal
