#include "core/ShareSection.h"

#include "common/InputError.h"
#include "relational/FactParser.h"

namespace relact::internal {
namespace {

std::vector<Fact> patterns(const ConfigNode& node) {
  std::vector<Fact> out;
  for (const std::string& text : node.strings()) {
    Fact pattern;
    try {
      pattern = parseFact(text, node.file());
    } catch (const InputError& e) {
      node.fail(node.name() + ": " + e.message());
    }
    if (pattern.negated) node.fail(node.name() + ": '" + text + "' cannot end in '!'");
    out.push_back(std::move(pattern));
  }
  return out;
}

}  // namespace

ShareSettings readShareSection(const ConfigNode& node, const std::string& scenarioName) {
  node.checkKeys({"domain", "name", "publish", "subscribe", "partition", "lease"});
  ShareSettings s;
  if (node.has("domain")) s.domain = node["domain"].integer(0, 232);
  s.name = node.has("name") ? node["name"].string() : scenarioName;
  if (s.name.empty())
    node.fail(
        "share needs a 'name' (the scenario has none to take): the other kernels see it "
        "as the origin of this kernel's facts");
  if (node.has("publish")) s.publish = patterns(node["publish"]);
  if (node.has("subscribe")) s.subscribe = patterns(node["subscribe"]);
  if (node.has("partition")) s.partition = node["partition"].string();
  if (const ConfigNode lease = node["lease"]) {
    s.lease = lease.number();
    if (!(s.lease >= 0.1 && s.lease <= 3600)) lease.mustBe("in [0.1, 3600] seconds");
  }
  if (s.publish.empty() && s.subscribe.empty())
    node.fail("share needs 'publish' or 'subscribe' patterns");
  return s;
}

}  // namespace relact::internal
