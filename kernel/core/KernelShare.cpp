// The kernel's side of fact sharing (docs/sharing.md): the bridge joins at the first tick,
// received facts are applied at tick boundaries, local changes go out as they are published.
#include "core/Kernel.h"
#include "relational/FactParser.h"
#include "share/FactBridge.h"

namespace relact::internal {

void Kernel::exchangeSharedFacts() {
  if (!sharingStarted_) startSharing();
  if (!share_) return;
  for (const Fact& fact : share_->receive()) state_.apply(fact);
}

void Kernel::startSharing() {
  sharingStarted_ = true;
  if (!scenario_.share) return;
  if (scenario_.kernel.clock == ClockMode::Lockstep)
    logger_.warning("share", "kernel.clock is lockstep: simulated time runs as fast as the "
                             "machine allows and does not follow the other kernels; sharing "
                             "kernels usually run clock: realtime");
  std::unique_ptr<FactBridge> bridge;
  try {
    bridge = std::make_unique<FactBridge>(
        *scenario_.share, [this](const std::string& message) { logger_.warning("share", message); });
  } catch (const std::exception& e) {
    // The kernel goes on alone; a strategy sees (error share).
    logger_.error("share", e.what());
    Fact fact;
    fact.symbols = {"error", "share"};
    fact.params.set("msg", std::string(e.what()));
    state_.apply(fact);
    return;
  }
  const ShareSettings& s = bridge->settings();
  logger_.info("share", "'" + s.name + "' on domain " + std::to_string(s.domain) +
                            (s.partition.empty() ? "" : ", partition '" + s.partition + "'"));
  {
    std::lock_guard<std::mutex> lock(shareMutex_);
    share_ = std::move(bridge);
  }
  // Facts that hold from before the first tick (the scenario's, rule files') go out now.
  for (const std::string& text : state_.sortedFacts()) share_->localAdd(parseFact(text, "share"));
}

void Kernel::shareChange(const StateChange& change) {
  if (!share_->mayPublish(change.fact.predicate())) return;
  if (change.op == ChangeOp::Add)
    share_->localAdd(change.fact.get());
  else
    share_->localRemove(change.fact.get());
}

void Kernel::flushSharedFacts() {
  if (share_) share_->flush();
}

void Kernel::stopSharing() {
  std::lock_guard<std::mutex> lock(shareMutex_);
  share_.reset();
}

std::string Kernel::factOrigin(const std::string& fact) const {
  std::lock_guard<std::mutex> lock(shareMutex_);
  if (!share_) return "";
  return share_->originOf(parseFact(fact, "factOrigin").tupleString());
}

}  // namespace relact::internal
