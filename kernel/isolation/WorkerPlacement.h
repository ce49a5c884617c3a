#pragma once
// Activity types that run in relact-worker children: one child per type (and build), started on
// the type's first instance, started afresh after it died; its instances are RemoteInstances.
#include <map>
#include <memory>
#include <string>

#include "isolation/ActivityPlacement.h"
#include "isolation/RemoteInstance.h"

namespace relact::internal {

class WorkerPlacement final : public ActivityPlacement {
 public:
  /// `world` (may be null) must outlive this placement.
  WorkerPlacement(World* world, WorkerLimits limits);
  ~WorkerPlacement() override;

  ActivityInstance* create(const PlacedType& type, Outcome* out) override;
  std::string processFault(ActivityInstance& instance) override;
  /// A tick starts: every child granted busy-waiting gets ready for its steps (the fast path).
  void announceTick();
  /// The live child for a type, or nullptr (for tests and the benchmark).
  std::shared_ptr<WorkerProcess> process(const std::string& typeName) const;

 private:
  /// Live children granted the fast path's busy-waiting, and how many may be: fewer than the
  /// CPUs this process may use.
  int spinningChildren() const;
  static int spinningChildrenAllowed();

  World* world_;
  WorkerLimits limits_;
  std::map<std::string, std::shared_ptr<WorkerProcess>> processes_;  ///< by type name
};

/// The relact-worker executable: $RELACT_WORKER, else next to the running program, else in the
/// bin/ folder beside the library this code is linked into; "" when none is found.
std::string findWorkerExecutable();

}  // namespace relact::internal
