// Segment distances to the primitive shapes (see GeometryDistance.h), from the one point
// distance in ShapeGeometry.
#include "GeometryDistance.h"

#include <algorithm>
#include <cmath>

#include "relact/ShapeGeometry.h"

namespace relact::geometry {

namespace {

/// The segment a + t d (shape frame) to a box of half sizes h, exactly: outside the box the
/// squared distance is sum_i max(0, |a_i + t d_i| - h_i)^2, a convex function whose derivative
/// is piecewise linear between the t where a coordinate crosses a face plane; its root is found
/// by interpolation between the two breakpoints that bracket it. When the segment enters the box
/// the signed distance is the largest face excess, a maximum of six affine functions of t whose
/// minimum is at an end or where two of them cross. Returns the parameter of the closest point.
double closestOnSegmentToBox(const Eigen::Vector3d& a, const Eigen::Vector3d& d,
                             const Eigen::Vector3d& h) {
  auto slope = [&](double t) {  // half the derivative of the squared outside distance
    double s = 0;
    for (int i = 0; i < 3; ++i) {
      const double p = a[i] + t * d[i];
      const double excess = std::abs(p) - h[i];
      if (excess > 0) s += (p < 0 ? -excess : excess) * d[i];
    }
    return s;
  };
  auto outside2 = [&](double t) {
    double s = 0;
    for (int i = 0; i < 3; ++i) {
      const double excess = std::abs(a[i] + t * d[i]) - h[i];
      if (excess > 0) s += excess * excess;
    }
    return s;
  };
  double breaks[8];
  int count = 0;
  breaks[count++] = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) continue;
    for (double face : {-h[i], h[i]}) {
      const double t = (face - a[i]) / d[i];
      if (t > 0.0 && t < 1.0) breaks[count++] = t;
    }
  }
  breaks[count++] = 1.0;
  for (int k = 1; k < count; ++k)  // insertion sort: at most eight values
    for (int m = k; m > 0 && breaks[m] < breaks[m - 1]; --m) std::swap(breaks[m], breaks[m - 1]);
  double t = 1.0;
  double previous = slope(0.0);
  if (previous >= 0) {
    t = 0.0;
  } else {
    for (int k = 1; k < count; ++k) {
      const double current = slope(breaks[k]);
      if (current < 0) {
        previous = current;
        continue;
      }
      const double span = breaks[k] - breaks[k - 1];
      t = breaks[k - 1] + span * (-previous / (current - previous));
      t = std::clamp(t, breaks[k - 1], breaks[k]);
      break;
    }
  }
  // Clearly outside (more than 1e-12 m): t is the closest point. Where the segment enters the
  // box the slope's root is its entry point, outside by rounding only: search inside too.
  if (outside2(t) > 1e-24) return t;
  // The segment meets the box: minimise the largest face excess.
  auto excess = [&](double s) {
    double e = -HUGE_VAL;
    for (int i = 0; i < 3; ++i) e = std::max(e, std::abs(a[i] + s * d[i]) - h[i]);
    return e;
  };
  double best = t, bestValue = excess(t);
  auto consider = [&](double s) {
    if (!(s >= 0.0 && s <= 1.0)) return;
    const double v = excess(s);
    if (v < bestValue) {
      best = s;
      bestValue = v;
    }
  };
  consider(0.0);
  consider(1.0);
  // Face excess functions sign * (a_i + t d_i) - h_i; where two of them are equal.
  for (int i = 0; i < 6; ++i) {
    const double si = i % 2 ? -1.0 : 1.0, ai = si * a[i / 2] - h[i / 2], di = si * d[i / 2];
    for (int j = i + 1; j < 6; ++j) {
      const double sj = j % 2 ? -1.0 : 1.0, aj = sj * a[j / 2] - h[j / 2], dj = sj * d[j / 2];
      if (di != dj) consider((aj - ai) / (di - dj));
    }
  }
  return bestValue < 0 ? best : t;  // a graze: the outside minimum stands
}

}  // namespace

PointDistance pointToShape(const Eigen::Vector3d& p, const Shape& shape,
                           const Eigen::Isometry3d& pose) {
  const ShapeDistance d = shapeDistance(shape, pose, p);
  return {d.distance, d.normal};
}

SegmentDistance segmentToShape(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Shape& shape, const Eigen::Isometry3d& pose) {
  // Everything in the shape's frame: one transform of the segment, not one per trial point.
  const Eigen::Matrix3d& R = pose.linear();
  const Eigen::Vector3d localA = R.transpose() * (a - pose.translation());
  const Eigen::Vector3d ab = R.transpose() * (b - a);
  const double length2 = ab.squaredNorm();
  auto atLocal = [&](double t) {
    const ShapeDistance d = shapeDistanceLocal(shape, localA + t * ab);
    return SegmentDistance{d.distance, d.normal, t};
  };
  auto toWorld = [&](SegmentDistance s) {
    s.normal = R * s.normal;
    return s;
  };
  if (length2 < 1e-24) return toWorld(atLocal(0.0));
  if (shape.type == ShapeType::Sphere) {  // the closest point to a ball's centre is exact
    const double t = std::clamp(-localA.dot(ab) / length2, 0.0, 1.0);
    return toWorld(atLocal(t));
  }
  if (shape.type == ShapeType::Box)
    return toWorld(atLocal(closestOnSegmentToBox(localA, ab, 0.5 * shape.size)));
  // f(t) = distance(a + t ab) is convex; its slope n(t).ab is non-decreasing. Find the slope's
  // root by regula falsi with the Illinois modification, safeguarded by bisection.
  SegmentDistance lo = atLocal(0.0);
  double slopeLo = lo.normal.dot(ab);
  if (slopeLo >= 0) return toWorld(lo);
  SegmentDistance hi = atLocal(1.0);
  double slopeHi = hi.normal.dot(ab);
  if (slopeHi <= 0) return toWorld(hi);
  SegmentDistance best = lo.distance < hi.distance ? lo : hi;
  int lastSide = 0;
  for (int iter = 0; iter < 80 && hi.t - lo.t > 1e-13; ++iter) {
    double t = (lo.t * slopeHi - hi.t * slopeLo) / (slopeHi - slopeLo);
    if (!(t > lo.t && t < hi.t) || iter % 8 == 7) t = 0.5 * (lo.t + hi.t);
    SegmentDistance mid = atLocal(t);
    const double slope = mid.normal.dot(ab);
    if (mid.distance < best.distance) best = mid;
    if (std::abs(slope) <= 1e-15 * length2) return toWorld(mid);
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
  return toWorld(best);
}

}  // namespace relact::geometry
