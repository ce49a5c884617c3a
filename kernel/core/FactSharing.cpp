#include "core/FactSharing.h"

#include "relational/FactParser.h"
#include "share/FactBridge.h"

namespace relact::internal {

FactSharing::FactSharing(SharedState& state, Logger& logger) : state_(state), logger_(logger) {}

FactSharing::~FactSharing() = default;

void FactSharing::configure(std::optional<ShareSettings> settings, bool lockstep) {
  settings_ = std::move(settings);
  lockstep_ = lockstep;
}

void FactSharing::exchange() {
  if (!joined_) join();
  if (!bridge_) return;
  for (const Fact& fact : bridge_->receive()) state_.apply(fact);
}

void FactSharing::join() {
  joined_ = true;
  if (!settings_) return;
  if (lockstep_)
    logger_.warning("share",
                    "kernel.clock is lockstep: simulated time runs as fast as the "
                    "machine allows and does not follow the other kernels; sharing "
                    "kernels usually run clock: realtime");
  std::unique_ptr<FactBridge> bridge = openBridge();
  if (!bridge) return;
  const ShareSettings& s = bridge->settings();
  logger_.info("share", "'" + s.name + "' on domain " + std::to_string(s.domain) +
                            (s.partition.empty() ? "" : ", partition '" + s.partition + "'"));
  {
    std::lock_guard<std::mutex> lock(mutex_);
    bridge_ = std::move(bridge);
  }
  // Facts that hold from before the first tick (the scenario's, rule files') go out now.
  for (const std::string& text : state_.sortedFacts()) bridge_->localAdd(parseFact(text, "share"));
}

std::unique_ptr<FactBridge> FactSharing::openBridge() {
  try {
    return std::make_unique<FactBridge>(
        *settings_, [this](const std::string& message) { logger_.warning("share", message); });
  } catch (const std::exception& e) {
    // The kernel goes on alone; a strategy sees (error share).
    logger_.error("share", e.what());
    Fact fact;
    fact.symbols = {"error", "share"};
    fact.params.set("msg", std::string(e.what()));
    state_.apply(fact);
    return nullptr;
  }
}

void FactSharing::publish(const StateChange& change) {
  if (!bridge_ || !bridge_->mayPublish(change.fact.predicate())) return;
  if (change.op == ChangeOp::Add)
    bridge_->localAdd(change.fact.get());
  else
    bridge_->localRemove(change.fact.get());
}

void FactSharing::flush() {
  if (bridge_) bridge_->flush();
}

void FactSharing::stop() {
  std::lock_guard<std::mutex> lock(mutex_);
  bridge_.reset();
}

std::string FactSharing::originOf(const std::string& fact) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!bridge_) return "";
  return bridge_->originOf(parseFact(fact, "factOrigin").tupleString());
}

}  // namespace relact::internal
