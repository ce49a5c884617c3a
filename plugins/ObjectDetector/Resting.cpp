#include "Resting.h"

#include <relact/ShapeGeometry.h>

#include <cmath>

namespace relact::internal {

double bottomHeight(const ObjectInfo& object) {
  // The shape's extent below its centre along world z: its support in direction -z.
  const Eigen::Vector3d down = object.pose.rotation().transpose() * Eigen::Vector3d(0, 0, -1);
  return object.pose.translation().z() - supportLocal(object.shape, down);
}

std::optional<double> surfaceHeightAt(const ObjectInfo& object, double x, double y) {
  const double startZ = object.pose.translation().z() + boundingRadius(object.shape) + 1.0;
  const Eigen::Isometry3d toLocal = object.pose.inverse();
  const Eigen::Vector3d origin = toLocal * Eigen::Vector3d(x, y, startZ);
  const Eigen::Vector3d down = toLocal.linear() * Eigen::Vector3d(0, 0, -1);
  const std::optional<double> t = rayEntryLocal(object.shape, origin, down);
  if (!t) return std::nullopt;
  return startZ - *t;
}

bool restsOn(const ObjectInfo& x, const ObjectInfo& y, double tolerance) {
  const Eigen::Vector3d c = x.pose.translation();
  const std::optional<double> top = surfaceHeightAt(y, c.x(), c.y());
  return top && std::abs(bottomHeight(x) - *top) <= tolerance;
}

}  // namespace relact::internal
