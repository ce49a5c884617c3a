#pragma once
// The kernel's side of fact sharing (docs/sharing.md): the bridge joins at the first tick (so
// `relact check` never does), received facts are applied at tick boundaries, local changes go
// out as they are published and are flushed at the end of the tick.
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "core/Logger.h"
#include "core/SharedState.h"
#include "share/ShareSettings.h"

namespace relact::internal {

class FactBridge;

class FactSharing {
 public:
  FactSharing(SharedState& state, Logger& logger);
  ~FactSharing();
  FactSharing(const FactSharing&) = delete;
  FactSharing& operator=(const FactSharing&) = delete;

  /// What the scenario shares (none: nothing); `lockstep` warns that the clocks will not follow.
  void configure(std::optional<ShareSettings> settings, bool lockstep);
  /// Joins at the first call; applies what other kernels shared since the last call.
  void exchange();
  /// A change of the local state, sent when the settings publish it.
  void publish(const StateChange& change);
  void flush();
  /// Leaves the domain.
  void stop();
  /// The share name of the kernel `fact` came from, "" for a fact of this kernel. Any thread.
  std::string originOf(const std::string& fact) const;

 private:
  void join();
  std::unique_ptr<FactBridge> openBridge();

  SharedState& state_;
  Logger& logger_;
  std::optional<ShareSettings> settings_;
  bool lockstep_ = false;
  bool joined_ = false;  ///< join() ran (whether or not a bridge came of it)
  std::unique_ptr<FactBridge> bridge_;
  mutable std::mutex mutex_;  ///< guards bridge_ for originOf from other threads
};

}  // namespace relact::internal
