#pragma once
// Where the instances of an activity type run: in the kernel's own process (the default), or
// in a relact-worker child (WorkerPlacement) that a crash or a hang cannot take the kernel with.
#include <string>

#include "relact/Registration.h"

namespace relact::internal {

/// What a placement needs to know of an activity type.
struct PlacedType {
  std::string name;
  const ActivityFactory* factory = nullptr;
  /// The plugin file as the kernel loaded it (its private copy): names the build.
  std::string loadedFile;
};

class ActivityPlacement {
 public:
  virtual ~ActivityPlacement() = default;
  /// Builds an instance; nullptr with *out filled when that fails.
  virtual ActivityInstance* create(const PlacedType& type, Outcome* out) = 0;
  /// For a failed instance: the signal that ended the process it ran in ("SIGSEGV", "SIGKILL",
  /// "exit"), or "" when the failure was an exception.
  virtual std::string processFault(ActivityInstance& instance) = 0;
};

class InProcessPlacement final : public ActivityPlacement {
 public:
  ActivityInstance* create(const PlacedType& type, Outcome* out) override {
    return type.factory->create(out);
  }
  std::string processFault(ActivityInstance&) override { return {}; }
};

}  // namespace relact::internal
