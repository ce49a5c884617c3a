#include "core/ShareSection.h"

#include "relational/FactParser.h"

namespace relact::internal {
namespace {

std::vector<Fact> patterns(const YamlReader& yaml, const YAML::Node& node, const std::string& what) {
  std::vector<Fact> out;
  for (const std::string& text : yaml.strings(node, what)) {
    Fact pattern;
    try {
      pattern = parseFact(text, yaml.file());
    } catch (const InputError& e) {
      yaml.fail(node, what + ": " + e.message());
    }
    if (pattern.negated) yaml.fail(node, what + ": '" + text + "' cannot end in '!'");
    out.push_back(std::move(pattern));
  }
  return out;
}

}  // namespace

ShareSettings readShareSection(const YamlReader& yaml, const YAML::Node& node,
                               const std::string& scenarioName) {
  yaml.expectMap(node, "share");
  yaml.checkKeys(node, "share", {"domain", "name", "publish", "subscribe", "partition", "lease"});
  ShareSettings s;
  if (node["domain"]) {
    double domain = yaml.number(node["domain"], "share.domain");
    if (!(domain >= 0 && domain <= 232) || domain != static_cast<int>(domain))
      yaml.fail(node["domain"], "share.domain must be an integer in 0..232");
    s.domain = static_cast<int>(domain);
  }
  s.name = node["name"] ? yaml.string(node["name"], "share.name") : scenarioName;
  if (s.name.empty())
    yaml.fail(node, "share needs a 'name' (the scenario has none to take): the other kernels "
                    "see it as the origin of this kernel's facts");
  if (node["publish"]) s.publish = patterns(yaml, node["publish"], "share.publish");
  if (node["subscribe"]) s.subscribe = patterns(yaml, node["subscribe"], "share.subscribe");
  if (node["partition"]) s.partition = yaml.string(node["partition"], "share.partition");
  if (node["lease"]) {
    s.lease = yaml.number(node["lease"], "share.lease");
    if (!(s.lease >= 0.1 && s.lease <= 3600))
      yaml.fail(node["lease"], "share.lease must be in [0.1, 3600] seconds");
  }
  if (s.publish.empty() && s.subscribe.empty())
    yaml.fail(node, "share needs 'publish' or 'subscribe' patterns");
  return s;
}

}  // namespace relact::internal
