#include "core/ActivityTable.h"

#include <algorithm>

namespace relact::internal {

ActivityTable::ActivityTable(Logger& logger, double workerStopTimeout, ServicesFor servicesFor)
    : logger_(logger),
      workerStopTimeout_(workerStopTimeout),
      servicesFor_(std::move(servicesFor)) {}

void ActivityTable::start(const Fact& fact, const ActivityType& type) {
  auto host = std::make_unique<ActivityHost>(servicesFor_(type), fact, type);
  ActivityHost* raw = host.get();
  hosts_[raw->key()] = std::move(host);
  startOrder_.push_back(raw->key());
  raw->start();
}

void ActivityTable::stop(const std::string& key) {
  auto it = hosts_.find(key);
  if (it == hosts_.end()) return;
  std::unique_ptr<ActivityHost> host = std::move(it->second);
  hosts_.erase(it);
  startOrder_.erase(std::find(startOrder_.begin(), startOrder_.end(), key));
  if (!host->stop(workerStopTimeout_)) {
    logger_.error(key, "the worker did not stop within " + formatNumber(workerStopTimeout_) +
                           " s; its library stays loaded until it does");
    zombies_.push_back(std::move(host));
  }
}

void ActivityTable::restart(const std::string& key, const ActivityType& type) {
  Fact fact = hosts_.at(key)->fact();
  stop(key);  // its worker has finished: the old instance goes at once
  start(fact, type);
}

void ActivityTable::stopAll() {
  while (!startOrder_.empty()) stop(startOrder_.back());
  for (auto& zombie : zombies_) {
    // A worker that never stops still runs code from its library: leak both rather than crash.
    if (!zombie->tryDestroy(workerStopTimeout_)) {
      logger_.error(zombie->key(), "worker still running at shutdown; leaving it loaded");
      zombie.release();
    }
  }
  zombies_.clear();
}

ActivityHost* ActivityTable::find(const std::string& key) const {
  auto it = hosts_.find(key);
  return it == hosts_.end() ? nullptr : it->second.get();
}

void ActivityTable::step(double dt) {
  for (const std::string& key : startOrder_) {
    auto it = hosts_.find(key);
    if (it != hosts_.end()) it->second->step(dt);
  }
}

void ActivityTable::interrupt(int signum) {
  for (const std::string& key : std::vector<std::string>(startOrder_)) {
    auto it = hosts_.find(key);
    if (it != hosts_.end()) it->second->interrupt(signum);
  }
}

void ActivityTable::retryZombies() {
  for (auto it = zombies_.begin(); it != zombies_.end();)
    it = (*it)->tryDestroy(0.0) ? zombies_.erase(it) : std::next(it);
}

bool ActivityTable::workerWithinWait(double budget) const {
  for (const auto& [key, host] : hosts_)
    if (host->workerRunning() && host->lockstepWait < budget) return true;
  return false;
}

void ActivityTable::chargeWait(double seconds) {
  for (const auto& [key, host] : hosts_)
    if (host->workerRunning()) host->lockstepWait += seconds;
}

}  // namespace relact::internal
