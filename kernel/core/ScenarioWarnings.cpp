#include "core/ScenarioWarnings.h"

#include <algorithm>
#include <cctype>
#include <deque>
#include <filesystem>
#include <unordered_map>
#include <unordered_set>

#include "core/PluginLibrary.h"
#include "relational/FactPattern.h"
#include "relact/ParamCheck.h"

namespace relact::internal {
namespace fs = std::filesystem;

namespace {

/// Rule conditions, the goal, fail patterns and `when` facts: what the scenario reads.
std::vector<FactPattern> readers(const Scenario& s) {
  std::vector<FactPattern> out;
  for (const Rule& rule : s.rules)
    for (const Fact& c : rule.conditions) out.emplace_back(c, rule.vars);
  if (s.goal) out.emplace_back(*s.goal);
  for (const Fact& f : s.fail) out.emplace_back(f);
  for (const ScriptedEvent& e : s.events)
    if (e.when) out.emplace_back(*e.when);
  return out;
}

/// The facts the scenario adds besides its `facts:`, a rule's effects with the rule's variables.
std::vector<FactPattern> writtenFacts(const Scenario& s) {
  std::vector<FactPattern> out;
  for (const Fact& f : s.rules.facts()) out.emplace_back(f);
  for (const Rule& rule : s.rules)
    for (const Fact& e : rule.effects)
      if (!e.negated) out.emplace_back(e, rule.vars);
  for (const ScriptedEvent& e : s.events)
    if (e.fact && !e.fact->negated) out.emplace_back(*e.fact);
  return out;
}

/// A fact of `predicate` is worth a warning if no reader matches it: it is no loaded type, and
/// it looks like one (capitalised) or is close to one.
bool mayWarn(const std::string& predicate, const std::vector<std::string>& types) {
  if (std::find(types.begin(), types.end(), predicate) != types.end()) return false;
  const bool capitalised = std::isupper(static_cast<unsigned char>(predicate.front())) != 0;
  return capitalised || !closestName(predicate, types).empty();
}

}  // namespace

std::vector<std::string> unreadActivityLikeFacts(const Scenario& scenario,
                                                 const std::vector<std::string>& types) {
  const std::vector<FactPattern> read = readers(scenario);
  std::vector<std::string> warnings;
  std::unordered_set<std::string> warned;
  // `w` has a predicate that passed mayWarn.
  auto consider = [&](const FactPattern& w) {
    const std::string& predicate = *w.predicate();
    // Whether some reader can match the fact for some binding of the rules' variables.
    if (std::any_of(read.begin(), read.end(), [&](const FactPattern& r) { return r.canUnify(w); }))
      return;
    const std::string text = w.fact().tupleString();
    if (!warned.insert(text).second) return;
    const std::string guess = closestName(predicate, types);
    warnings.push_back(scenario.file + ": " + text + " starts no activity: no activity type '" +
                       predicate + "' is loaded" +
                       (guess.empty() ? "" : " (did you mean " + guess + "?)") +
                       ", and no rule, goal, fail pattern or event reads it");
  };
  // `facts:` may hold 10^6 facts of a few predicates: the cheap test once per predicate, and a
  // pattern only for a fact that passes it.
  std::unordered_map<std::string, bool> candidates;
  for (const Fact& f : scenario.facts) {
    auto [it, fresh] = candidates.try_emplace(f.symbols.front());
    if (fresh) it->second = mayWarn(f.symbols.front(), types);
    if (it->second) consider(FactPattern(f));
  }
  for (const FactPattern& w : writtenFacts(scenario))
    if (w.predicate() && mayWarn(*w.predicate(), types)) consider(w);
  return warnings;
}

namespace {

bool holdsPlugin(const fs::path& folder) {
  std::error_code ec;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(folder, ec))
    if (entry.is_regular_file(ec) && entry.path().extension() == ".so")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return std::any_of(files.begin(), files.end(),
                     [](const fs::path& f) { return isPluginFile(f.string()); });
}

/// The nearest folder below `top` (breadth first, at most `depth` levels) that holds a plugin.
std::string pluginFolderBelow(const fs::path& top, int depth) {
  std::deque<std::pair<fs::path, int>> queue{{top, 0}};
  int visited = 0;
  while (!queue.empty() && visited++ < 500) {
    auto [folder, level] = queue.front();
    queue.pop_front();
    if (level > 0 && holdsPlugin(folder)) return folder.string();
    if (level == depth) continue;
    std::error_code ec;
    std::vector<fs::path> children;
    for (const auto& entry : fs::directory_iterator(folder, ec))
      if (entry.is_directory(ec) && entry.path().filename().string().front() != '.')
        children.push_back(entry.path());
    std::sort(children.begin(), children.end());
    for (const fs::path& child : children) queue.emplace_back(child, level + 1);
  }
  return {};
}

}  // namespace

std::vector<std::string> misplacedPluginFolders(const std::vector<std::string>& folders) {
  std::vector<std::string> warnings;
  for (const std::string& folder : folders) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec) || holdsPlugin(folder)) continue;
    const std::string below = pluginFolderBelow(folder, 3);
    if (!below.empty())
      warnings.push_back("plugin folder " + folder + " holds no plugin, but " + below +
                         " does: did you mean --plugin-path " + below + "?");
  }
  return warnings;
}

}  // namespace relact::internal
