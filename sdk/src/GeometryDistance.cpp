// Segment distances to the primitive shapes (see GeometryDistance.h), from the one point
// distance in ShapeGeometry.
#include "GeometryDistance.h"

#include <algorithm>
#include <cmath>

#include "relact/ShapeGeometry.h"

namespace relact::geometry {

PointDistance pointToShape(const Eigen::Vector3d& p, const Shape& shape,
                           const Eigen::Isometry3d& pose) {
  const ShapeDistance d = shapeDistance(shape, pose, p);
  return {d.distance, d.normal};
}

SegmentDistance segmentToShape(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Shape& shape, const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  auto at = [&](double t) {
    PointDistance d = pointToShape(a + t * ab, shape, pose);
    return SegmentDistance{d.distance, d.normal, t};
  };
  if (length2 < 1e-24) return at(0.0);
  if (shape.type == ShapeType::Sphere) {  // the closest point to a ball's centre is exact
    const double t = std::clamp((pose.translation() - a).dot(ab) / length2, 0.0, 1.0);
    return at(t);
  }
  // f(t) = distance(a + t ab) is convex; its slope n(t).ab is non-decreasing. Find the slope's
  // root by regula falsi with the Illinois modification, safeguarded by bisection.
  SegmentDistance lo = at(0.0);
  double slopeLo = lo.normal.dot(ab);
  if (slopeLo >= 0) return lo;
  SegmentDistance hi = at(1.0);
  double slopeHi = hi.normal.dot(ab);
  if (slopeHi <= 0) return hi;
  SegmentDistance best = lo.distance < hi.distance ? lo : hi;
  int lastSide = 0;
  for (int iter = 0; iter < 80 && hi.t - lo.t > 1e-13; ++iter) {
    double t = (lo.t * slopeHi - hi.t * slopeLo) / (slopeHi - slopeLo);
    if (!(t > lo.t && t < hi.t) || iter % 8 == 7) t = 0.5 * (lo.t + hi.t);
    SegmentDistance mid = at(t);
    const double slope = mid.normal.dot(ab);
    if (mid.distance < best.distance) best = mid;
    if (std::abs(slope) <= 1e-15 * length2) return mid;
    if (slope < 0) {
      lo = mid;
      slopeLo = slope;
      if (lastSide == -1) slopeHi *= 0.5;
      lastSide = -1;
    } else {
      hi = mid;
      slopeHi = slope;
      if (lastSide == 1) slopeLo *= 0.5;
      lastSide = 1;
    }
  }
  return best;
}

}  // namespace relact::geometry
