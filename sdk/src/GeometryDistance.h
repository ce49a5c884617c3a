#pragma once
// Signed distances from points and segments to the world's primitive shapes (private to the SDK
// library). Every shape is convex, so its signed distance is convex and 1-Lipschitz; along a
// segment it is a convex function of the segment parameter, minimised by a safeguarded root
// search on its derivative.
#include <Eigen/Geometry>

#include "relact/Shapes.h"

namespace relact::geometry {

struct PointDistance {
  double distance = 0.0;   ///< signed: negative inside the shape
  Eigen::Vector3d normal;  ///< gradient of the distance w.r.t. the point (unit)
};

struct SegmentDistance {
  double distance = 0.0;   ///< min over the segment of the signed point distance
  Eigen::Vector3d normal;  ///< gradient at the closest point
  double t = 0.0;          ///< closest point = a + t (b - a)
};

/// Signed distance of world point p to `shape` placed at world pose `pose`.
PointDistance pointToShape(const Eigen::Vector3d& p, const Shape& shape,
                           const Eigen::Isometry3d& pose);

/// Smallest signed distance from the segment a-b (a == b: a point) to the shape.
SegmentDistance segmentToShape(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Shape& shape, const Eigen::Isometry3d& pose);

}  // namespace relact::geometry
