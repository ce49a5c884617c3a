#pragma once
// The parameters of (ContactSensor){ ... } (docs/sensors.md), checked against the world.
#include <string>
#include <vector>

#include <relact/ActivityS.h>

namespace relact::internal {

struct ContactParams {
  std::vector<std::string> links;    ///< the robot links reported
  std::vector<std::string> objects;  ///< the world objects reported
};

/// Reads and checks the parameters against the robot's links and the world's objects. Throws
/// ActivityException naming the parameter ("ContactSensor: parameter links names 'x' ...").
ContactParams readContactParams(const ActivityS& activity, const std::vector<std::string>& links,
                                const std::vector<std::string>& objects);

}  // namespace relact::internal
