#pragma once
// The state of a recorded run at a time (relact replay --at T): the facts that held and the
// robot's last joint sample, rebuilt from the recording alone.
#include <string>
#include <vector>

#include "record/McapReader.h"

namespace relact::internal {

struct ReplayState {
  double time = 0.0;               ///< the time asked for
  std::vector<std::string> facts;  ///< sorted, as `relact run --final-state` writes them
  std::vector<std::string> jointNames;
  std::vector<double> q, qdot;  ///< empty without a robot
  double jointTime = -1.0;      ///< time of the joint sample (the last one at or before `time`)
};

class RunReplay {
 public:
  /// Reads the records it needs from `reader`. Throws InputError for a malformed message.
  explicit RunReplay(const McapReader& reader);
  /// The state after every change stamped at or before t.
  ReplayState at(double t) const;
  /// Time of the last record.
  double endTime() const { return endTime_; }

 private:
  struct FactChange {
    std::uint64_t ns;
    bool added;
    std::string fact;
  };
  struct JointSample {
    std::uint64_t ns;
    std::vector<double> q, qdot;
  };
  std::vector<FactChange> facts_;
  std::vector<JointSample> joints_;
  std::vector<std::string> jointNames_;
  double endTime_ = 0.0;
};

/// One JSON object: {"t", "facts", "joint_names", "q", "qdot", "joint_time"}.
std::string toJson(const ReplayState& state);
/// Facts one per line, then "# joints at t = ..." and "name value" lines.
std::string toText(const ReplayState& state);

}  // namespace relact::internal
