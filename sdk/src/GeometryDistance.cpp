// Signed distances to boxes, spheres, cylinders and capsules (see GeometryDistance.h).
#include "GeometryDistance.h"

#include <algorithm>
#include <cmath>

namespace relact::geometry {

namespace {

double signOf(double x) {
  return x < 0 ? -1.0 : 1.0;
}

/// Distances in the shape's own frame; the normal is in that frame too.
PointDistance boxDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& halfSize) {
  const Eigen::Vector3d excess = p.cwiseAbs() - halfSize;
  PointDistance out;
  if ((excess.array() > 0).any()) {
    const Eigen::Vector3d outside = excess.cwiseMax(0.0);
    out.distance = outside.norm();
    for (int i = 0; i < 3; ++i) out.normal[i] = signOf(p[i]) * outside[i] / out.distance;
    return out;
  }
  int face = 0;
  out.distance = excess.maxCoeff(&face);
  out.normal = Eigen::Vector3d::Zero();
  out.normal[face] = signOf(p[face]);
  return out;
}

PointDistance cylinderDistance(const Eigen::Vector3d& p, double radius, double halfLength) {
  const double r = p.head<2>().norm();
  const Eigen::Vector3d radial =
      r > 1e-15 ? Eigen::Vector3d(p.x() / r, p.y() / r, 0.0) : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d axial(0.0, 0.0, signOf(p.z()));
  const double dr = r - radius, dz = std::abs(p.z()) - halfLength;
  PointDistance out;
  if (dr > 0 || dz > 0) {
    const double qr = std::max(dr, 0.0), qz = std::max(dz, 0.0);
    out.distance = std::hypot(qr, qz);
    out.normal = (qr * radial + qz * axial) / out.distance;
  } else if (dr > dz) {
    out.distance = dr;
    out.normal = radial;
  } else {
    out.distance = dz;
    out.normal = axial;
  }
  return out;
}

/// Distance to a ball of `radius` around `centre`.
PointDistance ballDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& centre, double radius) {
  const Eigen::Vector3d v = p - centre;
  const double n = v.norm();
  PointDistance out;
  out.distance = n - radius;
  out.normal = n > 1e-15 ? Eigen::Vector3d(v / n) : Eigen::Vector3d::UnitZ();
  return out;
}

PointDistance localDistance(const Eigen::Vector3d& p, const Shape& s) {
  switch (s.type) {
    case ShapeType::Box:
      return boxDistance(p, 0.5 * s.size);
    case ShapeType::Cylinder:
      return cylinderDistance(p, s.radius, 0.5 * s.length);
    case ShapeType::Capsule: {
      const double h = 0.5 * s.length;
      return ballDistance(p, Eigen::Vector3d(0, 0, std::clamp(p.z(), -h, h)), s.radius);
    }
    case ShapeType::Sphere:
    default:
      return ballDistance(p, Eigen::Vector3d::Zero(), s.radius);
  }
}

}  // namespace

PointDistance pointToShape(const Eigen::Vector3d& p, const Shape& shape,
                           const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d& R = pose.linear();
  PointDistance d = localDistance(R.transpose() * (p - pose.translation()), shape);
  d.normal = R * d.normal;
  return d;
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
