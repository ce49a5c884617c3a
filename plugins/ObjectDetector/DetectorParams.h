#pragma once
// The parameters of (ObjectDetector){ ... } (docs/sensors.md), checked against the world.
#include <cstdint>
#include <string>
#include <vector>

#include <relact/ActivityS.h>

namespace relact::internal {

struct DetectorParams {
  double rate = 10.0;      ///< pose updates per second (at most one per tick)
  double noise = 0.0;      ///< standard deviation of the Gaussian pose noise per axis, m
  std::uint64_t seed = 1;  ///< seed of the noise, so that lockstep runs repeat exactly
  double onTolerance = 0.01;         ///< m between X's bottom and Y's top for (on X Y)
  std::vector<std::string> objects;  ///< the detected objects, in the world's order
};

/// Reads and checks the parameters; `worldObjects` are the world's object names in order.
/// Throws ActivityException naming the parameter ("ObjectDetector: parameter noise ...").
DetectorParams readDetectorParams(const ActivityS& activity,
                                  const std::vector<std::string>& worldObjects);

}  // namespace relact::internal
