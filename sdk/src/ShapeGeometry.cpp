// Distances, extents, ray entries and mass properties of boxes, spheres, cylinders and capsules
// (see ShapeGeometry.h). Cylinders and capsules have their axis along local z.
#include "relact/ShapeGeometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace relact {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

double signOf(double x) {
  return x < 0 ? -1.0 : 1.0;
}

ShapeDistance boxDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& halfSize) {
  const Eigen::Vector3d excess = p.cwiseAbs() - halfSize;
  ShapeDistance out;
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

ShapeDistance cylinderDistance(const Eigen::Vector3d& p, double radius, double halfLength) {
  const double r = p.head<2>().norm();
  const Eigen::Vector3d radial =
      r > 1e-15 ? Eigen::Vector3d(p.x() / r, p.y() / r, 0.0) : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d axial(0.0, 0.0, signOf(p.z()));
  const double dr = r - radius, dz = std::abs(p.z()) - halfLength;
  ShapeDistance out;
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
ShapeDistance ballDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& centre, double radius) {
  const Eigen::Vector3d v = p - centre;
  const double n = v.norm();
  ShapeDistance out;
  out.distance = n - radius;
  out.normal = n > 1e-15 ? Eigen::Vector3d(v / n) : Eigen::Vector3d::UnitZ();
  return out;
}

/// The parameter interval [enter, leave] of a ray inside a convex part; empty when enter > leave.
struct Interval {
  double enter = -kInf;
  double leave = kInf;
  bool empty() const { return enter > leave; }
  void intersect(const Interval& o) {
    enter = std::max(enter, o.enter);
    leave = std::min(leave, o.leave);
  }
};

constexpr Interval kMiss{kInf, -kInf};

/// The slab lo <= o + t d <= hi along one axis.
Interval slab(double o, double d, double lo, double hi) {
  if (std::abs(d) < 1e-12) return (o < lo || o > hi) ? kMiss : Interval{};
  double a = (lo - o) / d, b = (hi - o) / d;
  if (a > b) std::swap(a, b);
  return {a, b};
}

/// Where a t^2 + 2 b t + c <= 0 (the inside of a round part along the ray).
Interval quadratic(double a, double b, double c) {
  if (a < 1e-12) return c > 0 ? kMiss : Interval{};
  const double disc = b * b - a * c;
  if (disc < 0) return kMiss;
  const double root = std::sqrt(disc);
  return {(-b - root) / a, (-b + root) / a};
}

Interval ballInterval(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r) {
  return quadratic(d.squaredNorm(), o.dot(d), o.squaredNorm() - r * r);
}

Interval cylinderInterval(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double r, double h) {
  Interval side = quadratic(d.head<2>().squaredNorm(), o.head<2>().dot(d.head<2>()),
                            o.head<2>().squaredNorm() - r * r);
  side.intersect(slab(o.z(), d.z(), -h, h));
  return side;
}

Interval boxInterval(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                     const Eigen::Vector3d& half) {
  Interval in;
  for (int i = 0; i < 3; ++i) in.intersect(slab(o[i], d[i], -half[i], half[i]));
  return in;
}

std::optional<double> firstEntry(const Interval& in) {
  if (in.empty() || in.leave < 0) return std::nullopt;
  return std::max(in.enter, 0.0);
}

}  // namespace

ShapeDistance shapeDistanceLocal(const Shape& s, const Eigen::Vector3d& p) {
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
      break;
  }
  return ballDistance(p, Eigen::Vector3d::Zero(), s.radius);
}

ShapeDistance shapeDistance(const Shape& shape, const Eigen::Isometry3d& pose,
                            const Eigen::Vector3d& p) {
  const Eigen::Matrix3d& R = pose.linear();
  ShapeDistance d = shapeDistanceLocal(shape, R.transpose() * (p - pose.translation()));
  d.normal = R * d.normal;
  return d;
}

double boundingRadius(const Shape& s) {
  switch (s.type) {
    case ShapeType::Box:
      return s.size.norm() / 2;
    case ShapeType::Sphere:
      return s.radius;
    case ShapeType::Cylinder:
      return std::hypot(s.radius, s.length / 2);
    case ShapeType::Capsule:
      return s.radius + s.length / 2;
  }
  return 0;
}

double supportLocal(const Shape& s, const Eigen::Vector3d& dir) {
  const double axial = std::abs(dir.z());
  switch (s.type) {
    case ShapeType::Box:
      return dir.cwiseAbs().dot(s.size / 2);
    case ShapeType::Sphere:
      return s.radius;
    case ShapeType::Cylinder:
      return axial * s.length / 2 + s.radius * dir.head<2>().norm();
    case ShapeType::Capsule:
      return axial * s.length / 2 + s.radius;
  }
  return 0;
}

std::optional<double> rayEntryLocal(const Shape& s, const Eigen::Vector3d& o,
                                    const Eigen::Vector3d& d) {
  switch (s.type) {
    case ShapeType::Box:
      return firstEntry(boxInterval(o, d, s.size / 2));
    case ShapeType::Sphere:
      return firstEntry(ballInterval(o, d, s.radius));
    case ShapeType::Cylinder:
      return firstEntry(cylinderInterval(o, d, s.radius, s.length / 2));
    case ShapeType::Capsule: {
      // The union of the axis segment's cylinder and its two end balls: the earliest entry.
      const Eigen::Vector3d end(0, 0, s.length / 2);
      std::optional<double> first;
      for (const Interval& part : {cylinderInterval(o, d, s.radius, s.length / 2),
                                   ballInterval(o - end, d, s.radius),
                                   ballInterval(o + end, d, s.radius)})
        if (const std::optional<double> t = firstEntry(part))
          first = std::min(first.value_or(kInf), *t);
      return first;
    }
  }
  return std::nullopt;
}

double shapeVolume(const Shape& s) {
  switch (s.type) {
    case ShapeType::Box:
      return s.size.prod();
    case ShapeType::Sphere:
      return 4.0 / 3.0 * kPi * std::pow(s.radius, 3);
    case ShapeType::Cylinder:
      return kPi * s.radius * s.radius * s.length;
    case ShapeType::Capsule:
      return kPi * s.radius * s.radius * (s.length + 4.0 / 3.0 * s.radius);
  }
  return 0;
}

Eigen::Vector3d solidInertiaDiagonal(const Shape& s, double mass) {
  switch (s.type) {
    case ShapeType::Box: {
      const Eigen::Vector3d sq = s.size.cwiseProduct(s.size);
      return mass / 12 * Eigen::Vector3d(sq.y() + sq.z(), sq.x() + sq.z(), sq.x() + sq.y());
    }
    case ShapeType::Sphere:
      return Eigen::Vector3d::Constant(0.4 * mass * s.radius * s.radius);
    case ShapeType::Cylinder:
    case ShapeType::Capsule: {
      // A capsule as the cylinder of its segment: its caps are a small share of a long one.
      const double side = mass * (3 * s.radius * s.radius + s.length * s.length) / 12;
      return Eigen::Vector3d(side, side, mass * s.radius * s.radius / 2);
    }
  }
  return Eigen::Vector3d::Zero();
}

BoundingCapsule boundingCapsule(const Shape& s) {
  BoundingCapsule out;
  Eigen::Vector3d halfAxis = Eigen::Vector3d::Zero();
  switch (s.type) {
    case ShapeType::Sphere:
      out.radius = s.radius;
      break;
    case ShapeType::Capsule:
    case ShapeType::Cylinder:  // the caps stick out by one radius
      out.radius = s.radius;
      halfAxis.z() = s.length / 2;
      break;
    case ShapeType::Box: {
      int axis = 0;
      s.size.maxCoeff(&axis);
      const Eigen::Vector3d half = s.size / 2;
      out.radius = std::sqrt(half.squaredNorm() - half[axis] * half[axis]);
      halfAxis[axis] = std::max(0.0, half[axis] - out.radius);
      out.radius = std::max(out.radius, (half - halfAxis).norm());  // the ends cover the corners
      break;
    }
  }
  out.a = -halfAxis;
  out.b = halfAxis;
  return out;
}

const char* shapeTypeName(ShapeType type) {
  switch (type) {
    case ShapeType::Box:
      return "box";
    case ShapeType::Sphere:
      return "sphere";
    case ShapeType::Cylinder:
      return "cylinder";
    case ShapeType::Capsule:
      return "capsule";
  }
  return "?";
}

double capsuleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                       double radius) {
  const Eigen::Vector3d axis = b - a;
  const double length2 = axis.squaredNorm();
  const double s = length2 > 0 ? std::clamp((p - a).dot(axis) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + s * axis)).norm() - radius;
}

}  // namespace relact
