#include "core/Scenario.h"

#include <filesystem>
#include <fstream>
#include <functional>

#include "core/ShareSection.h"
#include "relational/FactParser.h"
#include "relational/RuleParser.h"

namespace relact::internal {
namespace fs = std::filesystem;

namespace {

class ScenarioReader {
 public:
  explicit ScenarioReader(const std::string& file) : file_(file) {}

  Scenario read() {
    Scenario s;
    s.file = file_;
    s.dir = fs::absolute(fs::path(s.file)).parent_path().string();
    const ConfigNode root = ConfigNode::load(file_, "the scenario");
    if (root.isNull()) root.fail("the scenario is empty");
    root.checkKeys({"name", "world", "kernel", "plugins", "facts", "rules_files", "rules", "events",
                    "goal", "fail", "planning", "share"});
    if (root.has("name")) s.name = root["name"].string();
    if (root.has("world") && !root["world"].isNull()) s.world = parseWorldSpec(root["world"]);
    if (root.has("kernel")) s.kernel = readKernel(root["kernel"]);
    if (root.has("plugins")) readPlugins(root["plugins"], s);
    if (root.has("facts")) s.facts = readFactList(root["facts"]);
    if (root.has("rules_files"))
      for (const std::string& f : root["rules_files"].strings())
        s.rules.append(loadRuleFile(resolve(s.dir, f)));
    if (root.has("rules")) s.rules.append(parseRulesYaml(root["rules"]));
    if (root.has("events")) s.events = readEvents(root["events"]);
    if (root.has("goal")) s.goal = fact(root["goal"]);
    if (root.has("fail")) s.fail = readFacts(root["fail"]);
    if (root.has("planning")) s.planningActions = readPlanning(root["planning"]);
    if (root.has("share")) s.share = readShareSection(root["share"], s.name);
    return s;
  }

 private:
  static std::string resolve(const std::string& dir, const std::string& path) {
    fs::path p(path);
    return p.is_absolute() ? p.string() : (fs::path(dir) / p).lexically_normal().string();
  }

  std::map<std::string, std::string> readPlanning(const ConfigNode& node) {
    node.checkKeys({"actions"});
    std::map<std::string, std::string> actions;
    if (!node.has("actions")) return actions;
    for (const auto& [action, entry] : node["actions"].entries()) {
      fact(entry);  // a template must read as a fact ($1 is a symbol)
      actions[action] = entry.string();
    }
    return actions;
  }

  KernelSettings readKernel(const ConfigNode& node) {
    node.checkKeys({"rate_hz", "clock", "timeout", "max_chain_iterations", "worker_wait",
                    "step_budget", "step_timeout", "worker_memory_mb", "worker_spin_us",
                    "realtime"});
    KernelSettings k;
    if (const ConfigNode rate = node["rate_hz"]) {
      k.rateHz = rate.number();
      if (!(k.rateHz > 0 && k.rateHz <= 100000)) rate.mustBe("in (0, 100000]");
    }
    if (node.has("clock"))
      k.clock = node["clock"].choice({"lockstep", "realtime"}) == "realtime" ? ClockMode::Realtime
                                                                             : ClockMode::Lockstep;
    if (node.has("timeout")) k.timeout = node["timeout"].number();
    if (node.has("max_chain_iterations"))
      k.maxChainIterations = node["max_chain_iterations"].integer(1, 1000000000);
    if (node.has("worker_wait")) k.workerWait = node["worker_wait"].number();
    if (node.has("step_budget")) k.stepBudget = node["step_budget"].number();
    if (node.has("step_timeout")) k.stepTimeout = node["step_timeout"].positive();
    if (node.has("worker_memory_mb")) k.workerMemoryMb = node["worker_memory_mb"].number();
    if (const ConfigNode spin = node["worker_spin_us"]) {
      k.workerSpinUs = spin.number();
      if (!(k.workerSpinUs >= 0 && k.workerSpinUs <= 10000)) spin.mustBe("in [0, 10000]");
    }
    if (node.has("realtime")) k.realtime = readRealtime(node["realtime"]);
    return k;
  }

  RealtimeSettings readRealtime(const ConfigNode& node) {
    RealtimeSettings r;
    if (node.isScalar()) {  // `realtime: false`: the normal scheduler, no locking, sleep only
      if (!node.boolean()) r = RealtimeSettings{0, false, 0.0};
      return r;
    }
    node.checkKeys({"priority", "lock_memory", "spin_us", "cpu_latency_us"});
    if (node.has("priority")) r.priority = node["priority"].integer(0, 99);
    if (node.has("lock_memory")) r.lockMemory = node["lock_memory"].boolean();
    if (node.has("spin_us")) r.spinSeconds = node["spin_us"].nonNegative() * 1e-6;
    if (node.has("cpu_latency_us")) r.cpuLatencyUs = node["cpu_latency_us"].integer(0, 1000000);
    return r;
  }

  void readPlugins(const ConfigNode& node, Scenario& s) {
    node.checkKeys({"path", "isolate"});
    if (node.has("path"))
      for (const std::string& p : node["path"].strings())
        s.pluginPaths.push_back(resolve(s.dir, p));
    if (node.has("isolate")) s.isolate = node["isolate"].strings();
  }

  /// A fact from a scalar; a malformed one is reported at the column where the problem is.
  Fact fact(const ConfigNode& node) {
    const std::string text = node.string();
    try {
      return parseFact(text, file_);
    } catch (const InputError& e) {
      // A quoted scalar's text starts one column after its opening quote.
      const int column = node.column() + (node.quoted() ? 1 : 0) + e.column() - 1;
      throw InputError(node.file(), node.line(), column, node.name() + ": " + e.message(),
                       node.path());
    }
  }

  /// `facts:` as ScenarioFacts: a list of scalars, one fact each (read without a node or a Fact
  /// per item), or one scalar, a fact or (with line breaks, a `|` block) a fact text.
  ScenarioFacts readFactList(const ConfigNode& node) {
    ScenarioFacts facts;
    if (node.isScalar()) {
      const std::string text = node.string();
      if (text.find('\n') == std::string::npos && !startsLiteralBlock(node)) {
        checkOneFact({text, node.line(), node.column(), node.quoted()}, [&] { return node; });
        facts.appendText(text, 1, text.find('#') == std::string::npos);
      } else {
        facts.appendText(text, checkFactText(node, text), true);
      }
      return facts;
    }
    node.forEachScalarItem([&](std::size_t index, const ConfigNode::ScalarItem& item) {
      checkOneFact(item, [&] { return node[index]; });
      // '#' starts a comment in a fact text but not in one fact: such an item keeps parseFact's
      // reading.
      facts.appendText(item.text, 1, item.text.find('#') == std::string_view::npos);
    });
    return facts;
  }

  /// `item` must be one fact, as parseFact reads it; the error is placed as fact() places it,
  /// named after `itsNode()` (a node made only for the error).
  void checkOneFact(const ConfigNode::ScalarItem& item,
                    const std::function<ConfigNode()>& itsNode) {
    try {
      FactParser parser(item.text, std::string(), 0);  // the error gets the file below
      parser.setComments(false);
      Fact parts;
      parser.readFactParts(symbols_, parts);
      parser.skipSpace();
      if (!parser.atEnd())
        parser.fail(std::string("unexpected '") + parser.peek() + "' after the fact");
    } catch (const InputError& e) {
      const ConfigNode node = itsNode();
      const int column = item.column + (item.quoted ? 1 : 0) + e.column() - 1;
      throw InputError(node.file(), item.line, column, node.name() + ": " + e.message(),
                       node.path());
    }
  }

  /// A block of facts in the original format; returns their number. An error names the file
  /// line and column of the bad fact: a `|` block's line k is the k-th line after its '|'.
  std::size_t checkFactText(const ConfigNode& node, const std::string& text) {
    std::size_t count = 0;
    try {
      FactParser parser(text, file_);
      Fact parts;
      for (parser.skipSpace(); !parser.atEnd(); parser.skipSpace(), ++count) {
        parts = Fact();
        parser.readFactParts(symbols_, parts);
      }
    } catch (const InputError& e) {
      const int line = node.line() + e.line();
      throw InputError(node.file(), line, blockIndent(line, text, e.line()) + e.column(),
                       node.name() + ": " + e.message(), node.path());
    }
    return count;
  }

  /// Whether the scalar is a `|` block (`|-` keeps a one-line block free of line breaks).
  bool startsLiteralBlock(const ConfigNode& node) const {
    const std::string raw = fileLine(node.line());
    return node.column() >= 1 && raw.size() >= std::size_t(node.column()) &&
           raw[node.column() - 1] == '|';
  }

  /// Line `number` of the scenario file, without its line break.
  std::string fileLine(int number) const {
    std::ifstream in(file_, std::ios::binary);
    std::string raw;
    for (int i = 0; i < number && std::getline(in, raw);) ++i;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    return raw;
  }

  /// How far the file's line `fileLine` is indented beyond the block's line `textLine`
  /// (yaml-cpp gives the block's place, not its indentation).
  int blockIndent(int fileLine, const std::string& text, int textLine) const {
    std::size_t start = 0;
    for (int i = 1; i < textLine; ++i) {
      start = text.find('\n', start);
      if (start == std::string::npos) return 0;
      ++start;
    }
    const std::size_t stop = text.find('\n', start);
    const std::size_t length = (stop == std::string::npos ? text.size() : stop) - start;
    const std::string raw = this->fileLine(fileLine);
    return raw.size() >= length ? static_cast<int>(raw.size() - length) : 0;
  }

  std::vector<Fact> readFacts(const ConfigNode& node) {
    if (node.isScalar()) return {fact(node)};
    std::vector<Fact> out;
    for (const ConfigNode& item : node.items()) out.push_back(fact(item));
    return out;
  }

  std::vector<ScriptedEvent> readEvents(const ConfigNode& node) {
    std::vector<ScriptedEvent> out;
    for (const ConfigNode& item : node.items()) out.push_back(readEvent(item));
    return out;
  }

  ScriptedEvent readEvent(const ConfigNode& node) {
    node.checkKeys({"at", "when", "after", "move", "to", "add", "remove"});
    ScriptedEvent e;
    e.line = node.line();
    if (node.has("at")) e.at = node["at"].number();
    if (node.has("when")) e.when = fact(node["when"]);
    if (node.has("after")) e.after = node["after"].number();
    if (e.at.has_value() == e.when.has_value())
      node.fail(node.name() + " needs exactly one of 'at' or 'when'");
    int actions = 0;
    if (node.has("move")) {
      e.moveObject = node["move"].string();
      node.require("to", "[x, y, z], where 'move' puts the object");
      const std::vector<double> to = node["to"].numbers(3);
      e.to = Eigen::Vector3d(to[0], to[1], to[2]);
      ++actions;
    }
    if (node.has("add")) {
      e.fact = fact(node["add"]);
      ++actions;
    }
    if (node.has("remove")) {
      e.fact = fact(node["remove"]);
      e.fact->negated = true;
      ++actions;
    }
    if (actions != 1) node.fail(node.name() + " needs exactly one of 'move', 'add' or 'remove'");
    return e;
  }

  std::string file_;
  std::vector<std::string_view> symbols_;  // reused while facts are checked
};

}  // namespace

Scenario loadScenario(const std::string& file) {
  if (!fs::exists(file)) throw InputError(file, 0, 0, "no such scenario file");
  return ScenarioReader(file).read();
}

}  // namespace relact::internal
